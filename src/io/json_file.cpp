#include "io/json_file.hpp"

#include <fstream>
#include <stdexcept>

#include "io/atomic_file.hpp"

namespace gaitlab {

void write_json_file(const std::filesystem::path& path, const Json& json) {
  // dump() first: a serialization error (a NaN is written as null, invalid
  // UTF-8 throws) must not leave a half-written file.
  const std::string text = json.dump(2) + "\n";
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

Json read_json_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  try {
    return Json::parse(in);
  } catch (const Json::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

}  // namespace gaitlab
