#include "io/result_directory.hpp"

#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "io/file_error.hpp"

namespace gaitlab {
namespace {

namespace fs = std::filesystem;

fs::path normal(const fs::path& p) {
  fs::path n = p.lexically_normal();
  if (n.filename().empty()) n = n.parent_path();  // "results/x/" -> "results/x"
  return n;
}

fs::path beside(const fs::path& out, const std::string& suffix) {
  return out.parent_path() / ("." + out.filename().string() + suffix);
}

// Removes every entry of `directory` whose name starts with `prefix`.
void remove_starting_with(const fs::path& directory, const std::string& prefix) {
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(directory, ec)) {
    if (e.path().filename().string().rfind(prefix, 0) == 0) fs::remove_all(e.path(), ec);
  }
}

}  // namespace

fs::path real_output_path(const fs::path& out) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(normal(out), ec), ec);
  if (ec) r = fs::absolute(normal(out)).lexically_normal();
  return normal(r);
}

OutputLock::OutputLock(const fs::path& real_out, const fs::path& shown) {
  const fs::path lock = beside(real_out, ".lock");
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw FileError(lock.string() + ": cannot open the lock: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    throw FileError(shown.string() + ": another gaitlab run is writing it (" + lock.string() +
                    " is locked)");
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

ResultDirectory::ResultDirectory(const fs::path& out, std::span<const InputPath> inputs)
    : out_(normal(out)) {
  require_apart_from_inputs(out_, inputs);
  std::error_code ec;
  const fs::path named_parent = out_.parent_path().empty() ? fs::path(".") : out_.parent_path();
  fs::create_directories(named_parent, ec);
  if (ec) throw FileError(out_.string() + ": cannot create its parent directory: " + ec.message());
  real_ = real_output_path(out_);
  if (fs::exists(real_) && !fs::is_directory(real_)) {
    throw FileError(out_.string() + ": exists and is not a directory");
  }
  // The set is swapped in by renaming, which the working directory (or a
  // directory holding it) refuses with EBUSY (issue 35, D11).
  const fs::path here = real_output_path(fs::current_path(ec));
  if (!ec && [&] {
        auto o = real_.begin(), h = here.begin();
        for (; o != real_.end(); ++o, ++h) {
          if (h == here.end() || *o != *h) return false;
        }
        return true;
      }()) {
    throw FileError(out_.string() + ": is or holds the working directory; a result replaces " +
                    "its directory whole, so name a directory of its own");
  }
  // The set replaces OUT whole, so OUT must be new, empty, or an earlier
  // result: never a directory of other files.
  if (fs::is_directory(real_) && !fs::is_empty(real_, ec)) {
    bool result = false;
    std::string names;
    for (const char* record : kResultRecords) {
      result = result || fs::exists(real_ / record);
      names += std::string(names.empty() ? "" : ", ") + record;
    }
    if (!result) {
      throw FileError(out_.string() + ": exists and holds no gaitlab result (none of " + names +
                      "); the result would replace it whole, so choose a new or empty --out");
    }
  }
  lock_.emplace(real_, out_);
  // Holding the lock, every temporary of OUT is a killed run's: remove them.
  remove_starting_with(real_.parent_path(), "." + real_.filename().string() + ".tmp-");
  temporary_ = beside(real_, ".tmp-" + std::to_string(::getpid()));
  fs::create_directory(temporary_, ec);
  if (ec) throw FileError(temporary_.string() + ": cannot create: " + ec.message());
}

ResultDirectory::~ResultDirectory() {
  std::error_code ec;
  if (!committed_ && !temporary_.empty()) fs::remove_all(temporary_, ec);
}

fs::path ResultDirectory::final_path_of(const fs::path& temporary_file) const {
  return out_ / temporary_file.lexically_relative(temporary_);
}

void ResultDirectory::commit() {
  std::error_code ec;
  // At the real path: through a symlink, the link stays and its target is
  // replaced (issue 35, D10: the link was replaced by a directory).
  if (fs::exists(real_)) {
    // One atomic step: the new set at OUT, the old one at the temporary.
    if (::renameat2(AT_FDCWD, temporary_.c_str(), AT_FDCWD, real_.c_str(), RENAME_EXCHANGE) != 0) {
      throw FileError(out_.string() + ": cannot swap the new results in: " + std::strerror(errno));
    }
    committed_ = true;
    fs::remove_all(temporary_, ec);  // the old set; a kill here leaves a stale temporary
  } else {
    fs::rename(temporary_, real_, ec);
    if (ec) throw FileError(out_.string() + ": cannot move the results in: " + ec.message());
    committed_ = true;
  }
}

ResultFiles::~ResultFiles() {
  std::error_code ec;
  if (!committed_) {
    for (const auto& [temporary, final] : files_) fs::remove(temporary, ec);
  }
}

fs::path ResultFiles::add(const fs::path& final) {
  require_replaceable_file(final, inputs_);
  const fs::path real = real_output_path(final);
  for (const auto& [temporary, other] : files_) {
    if (real_output_path(other) == real) {
      throw FileError(final.string() + ": named for two of the run's outputs (" + other.string() +
                      " too); give each its own file");
    }
  }
  std::error_code ec;
  fs::create_directories(real.parent_path(), ec);
  // One lock for the set, on its first file (the --out): a second run on
  // the same --out fails here, before any work (D3).
  if (locks_.empty()) locks_.push_back(std::make_unique<OutputLock>(real, final));
  // Holding the lock, a temporary of this file is a killed run's (D4).
  remove_starting_with(real.parent_path(), real.filename().string() + ".part-");
  fs::path temporary = real;
  temporary += ".part-" + std::to_string(::getpid());
  files_.emplace_back(temporary, real);
  return temporary;
}

void ResultFiles::commit() {
  for (const auto& [temporary, final] : files_) {
    if (fs::is_directory(final)) {
      throw FileError(final.string() + ": is a directory, not a file to write");
    }
  }
  for (const auto& [temporary, final] : files_) {
    std::error_code ec;
    fs::rename(temporary, final, ec);
    if (ec) throw FileError("cannot write " + final.string() + ": " + ec.message());
  }
  committed_ = true;
}

}  // namespace gaitlab
