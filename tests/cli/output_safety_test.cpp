// Issue 35's data-loss defects, one test each: an --out that is a special
// file (D1) or an input of the run (D2) is refused before any work, exit 1,
// one line naming both, and the thing named is left as it was.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>

#include "support/gaitlab_command.hpp"
#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::gaitlab;
using test::lines;
using test::read_text;
using test::TempDir;
using test::write_text;

const fs::path kPlan = fs::path(GAITLAB_SOURCE_DIR) / "tests/report/fixtures/plan";

void expect_refused(const CommandResult& r, const std::string& what, const std::string& args) {
  EXPECT_EQ(r.status, 1) << args << ": " << r.err;
  EXPECT_EQ(lines(r.err), 1) << args << ": " << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << args << ": " << r.err;
}

// Every single-file writer, onto a pipe: without the check each renamed a
// regular file over it (as root, over /dev/null too). A pipe stands for
// every special file because a test may make one; nothing here touches /dev.
TEST(OutputSafety, D1AnOutThatIsASpecialFileIsRefusedAndKept) {
  TempDir dir;
  const std::string k = (dir / "k.csv").string(), t = (dir / "t.csv").string();
  ASSERT_EQ(gaitlab(dir, "sample --out " + k).status, 0);
  ASSERT_EQ(gaitlab(dir, "inverse --in " + k + " --out " + t).status, 0);
  const fs::path pipe = dir / "pipe";
  ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
  for (const std::string& args :
       {"sample --out " + pipe.string(), "inverse --in " + k + " --out " + pipe.string(),
        "simulate --torques " + t + " --out " + pipe.string(),
        "simulate --torques " + t + " --out " + (dir / "s.csv").string() + " --events " +
            pipe.string()}) {
    expect_refused(gaitlab(dir, args), pipe.string() + ": exists and is a pipe", args);
    EXPECT_TRUE(fs::is_fifo(pipe)) << args;
  }
  EXPECT_FALSE(fs::exists(dir / "s.csv"));  // refused before any file was written
}

// Each command whose --out may name its own input, onto that input: without
// the check each exited 0 with the input gone.
TEST(OutputSafety, D2AnOutThatIsOrHoldsAnInputIsRefusedAndTheInputKept) {
  TempDir dir;
  const fs::path plan = dir / "plan";
  fs::copy(kPlan, plan, fs::copy_options::recursive);
  const std::string summary = read_text(plan / "summary.json");
  const std::string k = (dir / "k.csv").string(), t = (dir / "t.csv").string();
  ASSERT_EQ(gaitlab(dir, "sample --out " + k).status, 0);
  ASSERT_EQ(gaitlab(dir, "inverse --in " + k + " --out " + t).status, 0);
  const std::string kinematics = read_text(k), torques = read_text(t);
  write_text(dir / "s.ini", "[study]\nplan = " + plan.string() +
                                "\nlevels = 0\ntrials = 2\n[arm.a]\nside = direct\n");
  const std::string p = plan.string(), s = (dir / "s.ini").string();
  for (const std::string& args :
       {"replay --plan " + p + " --out " + p,
        "replay --plan " + p + " --out " + dir.path().string(), "study " + s + " --out " + p,
        "export-opensim --plan " + p + " --out " + p, "sensitivity --plan " + p + " --out " + p}) {
    expect_refused(gaitlab(dir, args), "the plan input", args);
    EXPECT_EQ(read_text(plan / "summary.json"), summary) << args;
  }
  expect_refused(gaitlab(dir, "study " + s + " --out " + s), "is the study_file input", s);
  expect_refused(gaitlab(dir, "inverse --in " + k + " --out " + k), "is the kinematics input", k);
  EXPECT_EQ(read_text(k), kinematics);
  expect_refused(gaitlab(dir, "simulate --torques " + t + " --out " + t), "is the torques input",
                 t);
  expect_refused(gaitlab(dir, "simulate --torques " + t + " --out " + (dir / "o.csv").string() +
                                  " --events " + t),
                 "is the torques input", t);
  EXPECT_EQ(read_text(t), torques);

  // merge onto one of its parts.
  const std::string a0 = (dir / "a0").string(), a1 = (dir / "a1").string();
  ASSERT_EQ(gaitlab(dir, "study " + s + " --shard 0/2 --out " + a0).status, 0);
  ASSERT_EQ(gaitlab(dir, "study " + s + " --shard 1/2 --out " + a1).status, 0);
  const std::string part = read_text(dir / "a0" / "trials.csv");
  expect_refused(gaitlab(dir, "merge " + a0 + " " + a1 + " --out " + a0), "is the part input", a0);
  EXPECT_EQ(read_text(dir / "a0" / "trials.csv"), part);
  EXPECT_EQ(gaitlab(dir, "merge " + a0 + " " + a1 + " --out " + (dir / "m").string()).status, 0);
}

}  // namespace
}  // namespace gaitlab
