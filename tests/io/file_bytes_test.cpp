#include "io/file_bytes.hpp"

#include <gtest/gtest.h>

#include <string>

#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

using test::error_of;
using test::TempDir;
using test::write_text;

TEST(FileBytes, HoldsARegularFileWhole) {
  TempDir dir;
  std::string text(300000, 'x');  // several pages
  text += "\nend";
  write_text(dir / "f.txt", text);
  const FileBytes bytes(dir / "f.txt");
  EXPECT_EQ(bytes.view(), text);
}

TEST(FileBytes, ReadsWhatCannotBeMapped) {
  TempDir dir;
  write_text(dir / "empty.txt", "");
  EXPECT_EQ(FileBytes(dir / "empty.txt").view(), "");
  // /proc files say size 0 but have content: the read path must take them.
  const FileBytes status("/proc/self/status");
  EXPECT_EQ(status.view().substr(0, 5), "Name:");
  EXPECT_EQ(FileBytes("/dev/null").view(), "");
}

TEST(FileBytes, NamesAFileItCannotOpen) {
  TempDir dir;
  EXPECT_EQ(error_of([&] { FileBytes(dir / "missing.csv"); }),
            (dir / "missing.csv").string() + ": cannot open for reading");
}

}  // namespace
}  // namespace gaitlab
