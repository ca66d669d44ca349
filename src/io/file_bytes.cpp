#include "io/file_bytes.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

#include "io/file_error.hpp"

namespace gaitlab {
namespace {

// Closes the descriptor on every path out of the constructor.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

FileBytes::FileBytes(const std::filesystem::path& path, std::uintmax_t limit) {
  // By the path's kind before opening: a FIFO's open would wait for a writer.
  require_input_file(path, limit);
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (file.fd < 0) throw FileError(path.string() + ": cannot open for reading");
  struct stat status {};
  if (::fstat(file.fd, &status) != 0) throw FileError(path.string() + ": read error");
  if (!S_ISREG(status.st_mode)) require_input_file(path, limit);  // replaced meanwhile
  if (status.st_size > 0) {
    const auto size = static_cast<std::size_t>(status.st_size);
    void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, file.fd, 0);
    if (p != MAP_FAILED) {
      mapping_ = p;
      data_ = static_cast<const char*>(p);
      size_ = size;
      return;
    }
  }
  // Not mappable (empty, or /proc's files that say size 0): read it, to
  // the limit.
  char buffer[1 << 16];
  for (;;) {
    const ::ssize_t got = ::read(file.fd, buffer, sizeof buffer);
    if (got == 0) break;
    if (got < 0) throw FileError(path.string() + ": read error");
    read_.append(buffer, static_cast<std::size_t>(got));
    if (read_.size() > limit) {
      throw FileError(path.string() + ": more than the " + std::to_string(limit) +
                      " bytes an input may have");
    }
  }
  data_ = read_.data();
  size_ = read_.size();
}

FileBytes::~FileBytes() {
  if (mapping_) ::munmap(mapping_, size_);
}

}  // namespace gaitlab
