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
}

// Issue 35, D6: /dev/zero grew past 4 GB and /dev/urandom never ended;
// devices, pipes and directories are refused by kind, at once, and a file
// beyond the limit by its size.
TEST(FileBytes, RefusesWhatIsNotARegularFileAndWhatIsTooLarge) {
  TempDir dir;
  for (const char* device : {"/dev/zero", "/dev/urandom", "/dev/null"}) {
    EXPECT_EQ(error_of([&] { FileBytes{device}; }),
              std::string(device) +
                  ": is a character device, not a regular file (gaitlab reads its inputs from "
                  "regular files)");
  }
  std::filesystem::create_directory(dir / "d");
  EXPECT_NE(error_of([&] { FileBytes(dir / "d"); }).find("is a directory"), std::string::npos);
  write_text(dir / "big.csv", std::string(100, 'x'));
  EXPECT_EQ(error_of([&] { FileBytes(dir / "big.csv", 99); }),
            (dir / "big.csv").string() + ": 100 bytes, beyond the 99 an input may have");
  EXPECT_EQ(FileBytes(dir / "big.csv", 100).view().size(), 100u);
}

TEST(FileBytes, NamesAFileItCannotOpen) {
  TempDir dir;
  EXPECT_EQ(error_of([&] { FileBytes(dir / "missing.csv"); }),
            (dir / "missing.csv").string() + ": cannot open for reading");
}

}  // namespace
}  // namespace gaitlab
