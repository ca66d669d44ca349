#include "io/json_file.hpp"

#include "io/atomic_file.hpp"

namespace gaitlab {

void write_json_file(const std::filesystem::path& path, const Json& json) {
  // dump() first: a serialization error (a NaN is written as null, invalid
  // UTF-8 throws) must not leave a half-written file.
  const std::string text = json.dump(2) + "\n";
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace gaitlab
