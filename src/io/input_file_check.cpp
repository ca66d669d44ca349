#include "io/input_file_check.hpp"

#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "io/file_error.hpp"

namespace gaitlab {

namespace fs = std::filesystem;

const char* file_kind_name(const fs::file_status& status) {
  return fs::is_directory(status)        ? "a directory"
         : fs::is_character_file(status) ? "a character device"
         : fs::is_block_file(status)     ? "a block device"
         : fs::is_fifo(status)           ? "a pipe"
         : fs::is_socket(status)         ? "a socket"
                                         : "not a regular file";
}

void require_input_file(const fs::path& path, std::uintmax_t limit) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_regular_file(status)) {
    throw FileError(path.string() + ": is " + file_kind_name(status) +
                    ", not a regular file (gaitlab reads its inputs from regular files)");
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > limit) {
    throw FileError(path.string() + ": " + std::to_string(size) + " bytes, beyond the " +
                    std::to_string(limit) + " an input may have");
  }
}

std::string read_document_text(const fs::path& path) {
  require_input_file(path, kMaxDocumentBytes);
  std::ifstream in(path, std::ios::binary);
  if (!in || !fs::is_regular_file(path)) {
    throw FileError(path.string() + ": cannot open (not a readable file)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  if (s.rfind("\xEF\xBB\xBF", 0) == 0) s.erase(0, 3);
  return s;
}

}  // namespace gaitlab
