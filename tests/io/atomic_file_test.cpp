#include "io/atomic_file.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

using test::read_text;
using test::TempDir;
using test::write_text;

TEST(AtomicFile, WritesTheWholeContentAndCreatesDirectories) {
  TempDir dir;
  const auto path = dir / "a/b/out.txt";
  write_file_atomically(path, [](std::ostream& out) { out << "hello\n"; });
  EXPECT_EQ(read_text(path), "hello\n");
}

TEST(AtomicFile, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  TempDir dir;
  const auto path = dir / "out.txt";
  write_text(path, "old\n");
  EXPECT_THROW(write_file_atomically(path,
                                     [](std::ostream& out) {
                                       out << "half of the new";
                                       throw std::runtime_error("interrupted");
                                     }),
               std::runtime_error);
  EXPECT_EQ(read_text(path), "old\n");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1);
}

TEST(AtomicFile, AnUnwritableTargetIsReportedWithItsPath) {
  TempDir dir;
  write_text(dir / "file", "x");
  // A path below a regular file cannot be created.
  const auto path = dir / "file/out.txt";
  const std::string message =
      test::error_of([&] { write_file_atomically(path, [](std::ostream& out) { out << "x"; }); });
  EXPECT_NE(message.find((dir / "file").string()), std::string::npos) << message;
}

}  // namespace
}  // namespace gaitlab
