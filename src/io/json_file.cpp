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
  Json j;
  try {
    j = Json::parse(in);
  } catch (const Json::exception& e) {
    throw FileError(path.string() + ": " + json_error_text(e));
  }
  // Every JSON the lab reads is an object of named fields: an array or a
  // scalar would surface later as nlohmann's "cannot use at() with array",
  // naming no key (issue 35, D11).
  if (!j.is_object()) {
    throw FileError(path.string() + ": not a JSON object (a gaitlab result file holds one), but " +
                    j.type_name());
  }
  return j;
}

std::string json_error_text(const Json::exception& e) {
  const std::string text = e.what();
  const auto tag_end = text.find("] ");
  return text.rfind("[json.exception.", 0) == 0 && tag_end != std::string::npos
             ? text.substr(tag_end + 2)
             : text;
}

}  // namespace gaitlab
