// A result written as one set. ResultDirectory: every file of a command's
// output directory goes into a fresh temporary directory beside it
// (".OUT.tmp-PID"), and commit() swaps that in with one atomic rename
// (renameat2 RENAME_EXCHANGE when OUT exists), so a run killed at any
// moment leaves the old set or the new one, never a mix. A lock (flock on
// ".OUT.lock" beside OUT, released by the kernel when a process dies) makes
// a second writer of the same OUT fail at once instead of mixing its files
// in. Temporaries a killed run left are removed by the next writer of OUT.
// ResultFiles does the same for outputs that are files side by side
// (`simulate`, `inverse`): each is written to a temporary and all are
// renamed at commit(), the record (the .json) last.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "io/output_path.hpp"

namespace gaitlab {

// The record file each command's result directory holds: a directory with
// one of them is an earlier result that a new run may replace.
inline constexpr const char* kResultRecords[] = {
    "summary.json",      "sweep.json",       "replay.json", "study.json",
    "reproduction.json", "sensitivity.json", "export.json", "scan.json"};

// An exclusive lock on one output, keyed on its real path (symlinks of
// the existing part resolved, so two names of one place share it): flock
// on ".NAME.lock" beside it, released by the kernel when the process dies.
// Throws FileError naming the output when another run holds it.
class OutputLock {
 public:
  OutputLock(const std::filesystem::path& real_out, const std::filesystem::path& shown);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

// The path with every symlink of its existing part resolved, "." and ".."
// removed and no trailing separator: where a result really goes.
std::filesystem::path real_output_path(const std::filesystem::path& out);

class ResultDirectory {
 public:
  // Throws FileError naming OUT if OUT is or holds one of `inputs`, if
  // another run holds its lock, if OUT is a file or a directory that is
  // neither empty nor an earlier gaitlab result (the set replaces OUT
  // whole), or if the temporary cannot be made. Made before the command's
  // work, so that a refusal costs nothing.
  explicit ResultDirectory(const std::filesystem::path& out,
                           std::span<const InputPath> inputs = {});
  ~ResultDirectory();
  ResultDirectory(const ResultDirectory&) = delete;
  ResultDirectory& operator=(const ResultDirectory&) = delete;

  // Where the set is written until commit().
  const std::filesystem::path& path() const { return temporary_; }
  // Where it will be, as named.
  const std::filesystem::path& final_path() const { return out_; }
  // The final path of a file written at `temporary_file` (below path()).
  std::filesystem::path final_path_of(const std::filesystem::path& temporary_file) const;
  // Swaps the set in. Throws FileError if the rename fails (the old set stays).
  void commit();

 private:
  std::filesystem::path out_;   // as named (for messages and records)
  std::filesystem::path real_;  // where it is (symlinks resolved): what the lock and swap use
  std::filesystem::path temporary_;
  std::optional<OutputLock> lock_;
  bool committed_ = false;
};

class ResultFiles {
 public:
  // The files will replace none of `inputs`.
  explicit ResultFiles(std::vector<InputPath> inputs = {}) : inputs_(std::move(inputs)) {}
  ~ResultFiles();
  ResultFiles(const ResultFiles&) = delete;
  ResultFiles& operator=(const ResultFiles&) = delete;

  // A temporary to write `final` at; renamed there by commit(), in the
  // order the files were added. Throws FileError (require_replaceable_file)
  // when `final` is a special file, one of the inputs or already added,
  // and, for the first file (the set's --out), when another run holds its
  // lock. Holding it, removes the temporaries a killed run left.
  std::filesystem::path add(const std::filesystem::path& final);
  void commit();

 private:
  std::vector<InputPath> inputs_;
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> files_;  // temporary, final
  std::vector<std::unique_ptr<OutputLock>> locks_;
  bool committed_ = false;
};

}  // namespace gaitlab
