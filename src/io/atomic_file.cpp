#include "io/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "io/file_error.hpp"
#include "io/output_path.hpp"

namespace gaitlab {

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write) {
  namespace fs = std::filesystem;
  require_replaceable_file(path);  // never rename over a device or a pipe
  const fs::path parent = path.parent_path();
  std::error_code ec;
  if (!parent.empty()) {
    fs::create_directories(parent, ec);
    if (ec) {
      throw FileError("cannot create directory " + parent.string() + ": " + ec.message());
    }
  }
  // The pid keeps concurrent writers (parallel runs into one directory) apart.
  fs::path temporary = path;
  temporary += ".tmp." + std::to_string(::getpid());

  const auto fail = [&](const std::string& why) {
    fs::remove(temporary, ec);
    throw FileError("cannot write " + path.string() + ": " + why);
  };
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) fail(std::strerror(errno));
    try {
      write(out);
    } catch (...) {
      out.close();
      fs::remove(temporary, ec);
      throw;
    }
    out.flush();
    if (!out) fail("write failed (disk full?)");
    out.close();
    if (!out) fail("close failed");
  }
  fs::rename(temporary, path, ec);
  if (ec) fail(ec.message());
}

}  // namespace gaitlab
