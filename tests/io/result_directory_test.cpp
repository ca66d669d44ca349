#include "io/result_directory.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "io/file_error.hpp"
#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

namespace fs = std::filesystem;
using test::read_text;
using test::TempDir;
using test::write_text;

// An earlier result at OUT: two files.
void old_set(const fs::path& out) {
  fs::create_directories(out);
  write_text(out / "summary.json", "old");
  write_text(out / "extra.csv", "old");
}

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(ResultDirectory, ACommittedSetReplacesTheOldOneWhole) {
  TempDir dir;
  const fs::path out = dir / "out";
  old_set(out);
  {
    ResultDirectory set(out);
    write_text(set.path() / "summary.json", "new");
    EXPECT_EQ(read_text(out / "summary.json"), "old");  // nothing shows before commit
    set.commit();
  }
  EXPECT_EQ(read_text(out / "summary.json"), "new");
  EXPECT_FALSE(fs::exists(out / "extra.csv"));  // the old set's files are gone with it
  // Beside OUT: the lock file, and no temporary.
  EXPECT_EQ(entries(dir.path()), 2u);
  for (const auto& e : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

TEST(ResultDirectory, AnUncommittedSetLeavesTheOldOne) {
  TempDir dir;
  const fs::path out = dir / "out";
  old_set(out);
  {
    ResultDirectory set(out);
    write_text(set.path() / "summary.json", "new");
  }  // an exception on the way: no commit
  EXPECT_EQ(read_text(out / "summary.json"), "old");
  EXPECT_EQ(read_text(out / "extra.csv"), "old");
}

TEST(ResultDirectory, AKilledWriterLeavesTheOldSetAndTheNextWriterCleansUp) {
  // The child dies mid-write (_exit: no destructors, as under SIGKILL).
  TempDir dir;
  const fs::path out = dir / "out";
  old_set(out);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ResultDirectory set(out);
    write_text(set.path() / "summary.json", "half");
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_EQ(read_text(out / "summary.json"), "old");
  std::size_t stale = 0;
  for (const auto& e : fs::directory_iterator(dir.path())) {
    stale += e.path().filename().string().find(".tmp-") != std::string::npos;
  }
  EXPECT_EQ(stale, 1u);
  { ResultDirectory next(out); }  // the next writer of OUT removes it
  for (const auto& e : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

TEST(ResultDirectory, ASecondWriterOfOneOutFailsAtOnce) {
  TempDir dir;
  ResultDirectory first(dir / "out");
  // The lock is per open file description: another process (or here,
  // another open) cannot take it while the first holds it.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      ResultDirectory second(dir / "out");
    } catch (const FileError& e) {
      ::_exit(std::string(e.what()).find("another gaitlab run is writing it") != std::string::npos
                  ? 42
                  : 1);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 42);
}

TEST(ResultDirectory, NeverReplacesADirectoryOfOtherFiles) {
  TempDir dir;
  fs::create_directories(dir / "mine");
  write_text(dir / "mine" / "thesis.tex", "precious");
  EXPECT_THROW(ResultDirectory(dir / "mine"), FileError);
  EXPECT_EQ(read_text(dir / "mine" / "thesis.tex"), "precious");
  write_text(dir / "file", "x");
  EXPECT_THROW(ResultDirectory(dir / "file"), FileError);
  fs::create_directories(dir / "empty");
  EXPECT_NO_THROW(ResultDirectory(dir / "empty"));
}

TEST(ResultFiles, RenamesAllOrNone) {
  TempDir dir;
  fs::create_directories(dir / "events.csv");  // a directory where a file must go
  {
    // Refused when added, before the work (io/output_path.hpp); the files
    // added before it are removed with the set.
    ResultFiles files;
    write_text(files.add(dir / "out.csv"), "trajectory");
    EXPECT_THROW(files.add(dir / "events.csv"), FileError);
  }
  {
    // A directory made there after the check is still refused at commit.
    fs::remove(dir / "events.csv");
    ResultFiles files;
    write_text(files.add(dir / "out.csv"), "trajectory");
    write_text(files.add(dir / "events.csv"), "events");
    fs::remove(dir / ("events.csv.part-" + std::to_string(::getpid())));
    fs::create_directories(dir / "events.csv");
    EXPECT_THROW(files.commit(), FileError);
  }
  EXPECT_FALSE(fs::exists(dir / "out.csv"));  // nothing left behind
  for (const auto& e : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename().string().find(".part-"), std::string::npos) << e.path();
  }
  ResultFiles files;
  write_text(files.add(dir / "a.csv"), "a");
  write_text(files.add(dir / "a.json"), "record");
  files.commit();
  EXPECT_EQ(read_text(dir / "a.csv"), "a");
  EXPECT_EQ(read_text(dir / "a.json"), "record");
}

}  // namespace
}  // namespace gaitlab
