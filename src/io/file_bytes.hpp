// The whole content of an input file, for the readers that parse large
// files (trajectories of 10^5 rows): a regular file is mapped read-only and
// its pages are mapped in one go, so the reader neither copies it nor takes
// a page fault per 4 KiB; a regular file that says it is empty (/proc's) is
// read, up to the limit. Anything else (a device, a pipe) is refused by
// kind (io/input_file_check.hpp). (A file truncated by another process
// while it is mapped would end the reader with SIGBUS; the lab's inputs are
// not written while read.)
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "io/input_file_check.hpp"

namespace gaitlab {

class FileBytes {
 public:
  // Throws std::runtime_error "PATH: cannot open for reading" or "PATH:
  // read error", FileError for a file that is not regular or holds more
  // than `limit` bytes.
  explicit FileBytes(const std::filesystem::path& path, std::uintmax_t limit = kMaxTableBytes);
  ~FileBytes();
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;

  std::string_view view() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  void* mapping_ = nullptr;  // munmap'ed by the destructor
  std::string read_;         // the bytes of a file that cannot be mapped
};

}  // namespace gaitlab
