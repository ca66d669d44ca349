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

}  // namespace

ResultDirectory::ResultDirectory(const fs::path& out, std::span<const InputPath> inputs)
    : out_(normal(out)) {
  require_apart_from_inputs(out_, inputs);
  std::error_code ec;
  const fs::path parent = out_.parent_path().empty() ? fs::path(".") : out_.parent_path();
  fs::create_directories(parent, ec);
  if (ec) throw FileError(out_.string() + ": cannot create its parent directory: " + ec.message());
  if (fs::exists(out_) && !fs::is_directory(out_)) {
    throw FileError(out_.string() + ": exists and is not a directory");
  }
  // The set replaces OUT whole, so OUT must be new, empty, or an earlier
  // result: never a directory of other files.
  if (fs::is_directory(out_) && !fs::is_empty(out_, ec)) {
    bool result = false;
    std::string names;
    for (const char* record : kResultRecords) {
      result = result || fs::exists(out_ / record);
      names += std::string(names.empty() ? "" : ", ") + record;
    }
    if (!result) {
      throw FileError(out_.string() + ": exists and holds no gaitlab result (none of " + names +
                      "); the result would replace it whole, so choose a new or empty --out");
    }
  }
  const fs::path lock = beside(out_, ".lock");
  lock_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_ < 0) throw FileError(lock.string() + ": cannot open the lock: " + std::strerror(errno));
  if (::flock(lock_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_);
    throw FileError(out_.string() + ": another gaitlab run is writing it (" + lock.string() +
                    " is locked)");
  }
  // Holding the lock, every temporary of OUT is a killed run's: remove them.
  const std::string stale = "." + out_.filename().string() + ".tmp-";
  for (const fs::directory_entry& e : fs::directory_iterator(parent, ec)) {
    if (e.path().filename().string().rfind(stale, 0) == 0) fs::remove_all(e.path(), ec);
  }
  temporary_ = beside(out_, ".tmp-" + std::to_string(::getpid()));
  fs::create_directory(temporary_, ec);
  if (ec) {
    ::close(lock_);
    throw FileError(temporary_.string() + ": cannot create: " + ec.message());
  }
}

ResultDirectory::~ResultDirectory() {
  std::error_code ec;
  if (!committed_) fs::remove_all(temporary_, ec);
  if (lock_ >= 0) ::close(lock_);  // releases the flock
}

fs::path ResultDirectory::final_path_of(const fs::path& temporary_file) const {
  return out_ / temporary_file.lexically_relative(temporary_);
}

void ResultDirectory::commit() {
  std::error_code ec;
  if (fs::exists(out_)) {
    // One atomic step: the new set at OUT, the old one at the temporary.
    if (::renameat2(AT_FDCWD, temporary_.c_str(), AT_FDCWD, out_.c_str(), RENAME_EXCHANGE) != 0) {
      throw FileError(out_.string() + ": cannot swap the new results in: " + std::strerror(errno));
    }
    committed_ = true;
    fs::remove_all(temporary_, ec);  // the old set; a kill here leaves a stale temporary
  } else {
    fs::rename(temporary_, out_, ec);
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
  fs::path temporary = final;
  temporary += ".part-" + std::to_string(::getpid());
  files_.emplace_back(temporary, final);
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
