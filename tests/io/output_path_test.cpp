#include "io/output_path.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include "io/file_error.hpp"
#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

namespace fs = std::filesystem;
using test::TempDir;
using test::write_text;

// The message of the FileError f throws, or "" when it throws none.
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

TEST(OutputPath, ANewPathOrARegularFileMayBeReplaced) {
  TempDir dir;
  write_text(dir / "old.csv", "x");
  EXPECT_EQ(refusal([&] { require_replaceable_file(dir / "new.csv"); }), "");
  EXPECT_EQ(refusal([&] { require_replaceable_file(dir / "old.csv"); }), "");
  fs::create_symlink(dir / "old.csv", dir / "link.csv");  // a link to a regular file
  EXPECT_EQ(refusal([&] { require_replaceable_file(dir / "link.csv"); }), "");
}

TEST(OutputPath, DevicesPipesAndDirectoriesAreRefusedByKind) {
  TempDir dir;
  ASSERT_EQ(::mkfifo((dir / "pipe").c_str(), 0600), 0);
  fs::create_directory(dir / "folder");
  EXPECT_NE(refusal([] { require_replaceable_file("/dev/null"); }).find("a character device"),
            std::string::npos);
  EXPECT_NE(refusal([&] { require_replaceable_file(dir / "pipe"); }).find("is a pipe"),
            std::string::npos);
  EXPECT_NE(refusal([&] { require_replaceable_file(dir / "folder"); }).find("a directory"),
            std::string::npos);
  // Through a symlink, the thing it names counts.
  fs::create_symlink("/dev/null", dir / "null");
  EXPECT_NE(refusal([&] { require_replaceable_file(dir / "null"); }), "");
}

TEST(OutputPath, AnInputByAnyNameIsRefusedWithItsRole) {
  TempDir dir;
  write_text(dir / "k.csv", "x");
  fs::create_hard_link(dir / "k.csv", dir / "hard.csv");
  fs::create_symlink(dir / "k.csv", dir / "soft.csv");
  const std::vector<InputPath> inputs{{"kinematics", dir / "k.csv"}};
  for (const fs::path& out :
       {dir / "k.csv", dir / "." / "k.csv", dir / "hard.csv", dir / "soft.csv"}) {
    const std::string why = refusal([&] { require_replaceable_file(out, inputs); });
    EXPECT_NE(why.find("is the kinematics input"), std::string::npos) << out << ": " << why;
  }
  EXPECT_EQ(refusal([&] { require_replaceable_file(dir / "other.csv", inputs); }), "");
}

TEST(OutputPath, ADirectoryThatIsOrHoldsAnInputIsRefused) {
  TempDir dir;
  fs::create_directories(dir / "plan" / "deeper");
  write_text(dir / "plan" / "summary.json", "{}");
  const std::vector<InputPath> plan{{"plan", dir / "plan"}};
  EXPECT_NE(refusal([&] { require_apart_from_inputs(dir / "plan", plan); }).find("is the plan"),
            std::string::npos);
  EXPECT_NE(refusal([&] { require_apart_from_inputs(dir / "plan/", plan); }), "");
  EXPECT_NE(refusal([&] { require_apart_from_inputs(dir.path(), plan); }).find("holds the plan"),
            std::string::npos);
  const std::vector<InputPath> file{{"part", dir / "plan" / "deeper" / "trials.csv"}};
  EXPECT_NE(refusal([&] { require_apart_from_inputs(dir / "plan", file); }), "");
  // Below an input, or beside it, is apart: replay's default PLAN/replay.
  EXPECT_EQ(refusal([&] { require_apart_from_inputs(dir / "plan" / "replay", plan); }), "");
  EXPECT_EQ(refusal([&] { require_apart_from_inputs(dir / "plans", plan); }), "");
}

}  // namespace
}  // namespace gaitlab
