#include "io/json_file.hpp"

#include <fstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/input_file_check.hpp"

namespace gaitlab {

void write_json_file(const std::filesystem::path& path, const Json& json) {
  // dump() first: a serialization error (a NaN is written as null, invalid
  // UTF-8 throws) must not leave a half-written file.
  const std::string text = json.dump(2) + "\n";
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

Json read_json_file(const std::filesystem::path& path) {
  require_input_file(path, kMaxDocumentBytes);
  std::ifstream in(path);
  if (!in || !std::filesystem::is_regular_file(path)) {
    throw FileError(path.string() + ": cannot open");
  }
  try {
    return Json::parse(in);
  } catch (const Json::exception& e) {
    throw FileError(path.string() + ": " + json_error_text(e));
  }
}

std::string json_error_text(const Json::exception& e) {
  const std::string text = e.what();
  const auto tag_end = text.find("] ");
  return text.rfind("[json.exception.", 0) == 0 && tag_end != std::string::npos
             ? text.substr(tag_end + 2)
             : text;
}

}  // namespace gaitlab
