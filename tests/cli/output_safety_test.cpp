// Issue 35's data-loss defects, one test each: an --out that is a special
// file (D1) or an input of the run (D2) is refused before any work, exit 1,
// one line naming both, and the thing named is left as it was.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>

#include "io/result_directory.hpp"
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

// D3: two runs on one --out of inverse or simulate both exited 0, their
// files mixed. The set's first file is locked as a result directory is: a
// run already holding it (here, this test) makes the second fail at once.
// D4: temporaries a killed run left beside the outputs stayed after a
// successful rerun; the next writer removes them.
TEST(OutputSafety, D3D4SingleFileSetsAreLockedAndCleanUpAfterAKilledRun) {
  TempDir dir;
  const std::string k = (dir / "k.csv").string(), o = (dir / "o.csv").string();
  ASSERT_EQ(gaitlab(dir, "sample --out " + k).status, 0);
  {
    const OutputLock held(real_output_path(dir / "o.csv"), dir / "o.csv");
    expect_refused(gaitlab(dir, "inverse --in " + k + " --out " + o),
                   "another gaitlab run is writing it", o);
  }
  for (const char* stale : {"o.csv.part-99999", "o.json.part-99999.tmp.99999"}) {
    write_text(dir / stale, "killed");
  }
  ASSERT_EQ(gaitlab(dir, "inverse --in " + k + " --out " + o).status, 0);
  for (const auto& e : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename().string().find(".part-"), std::string::npos) << e.path();
  }
}

// D3: a kill between a single-file set's renames left o.csv new beside
// o.json old. The record lists each file with its hash (renamed last), and
// every reader that hashes an input checks it: the mixed set is refused,
// naming both files; the whole set reads.
TEST(OutputSafety, D3AMixedSingleFileSetIsRefusedOnRead) {
  TempDir dir;
  const std::string k = (dir / "k.csv").string(), o = (dir / "o.csv").string();
  ASSERT_EQ(gaitlab(dir, "sample --out " + k).status, 0);
  ASSERT_EQ(gaitlab(dir, "inverse --in " + k + " --out " + o).status, 0);
  const std::string sim = "simulate --torques " + o + " --out " + (dir / "s.csv").string();
  ASSERT_EQ(gaitlab(dir, sim).status, 0);  // the whole set
  const std::string old_record = read_text(dir / "o.json");
  ASSERT_EQ(gaitlab(dir, "sample --duration 0.5 --out " + k).status, 0);
  ASSERT_EQ(gaitlab(dir, "inverse --in " + k + " --out " + o).status, 0);
  write_text(dir / "o.json", old_record);  // as a kill before the record's rename leaves it
  expect_refused(gaitlab(dir, sim), o + ": does not match its record " + (dir / "o.json").string(),
                 sim);
}

// D10: the lock was keyed on the path's name, so a writer through a symlink
// to the same directory was not refused, and its commit replaced the link
// with a directory. The lock and the swap now use the real path.
TEST(OutputSafety, D10ASymlinkedOutShareTheLockAndStaysALink) {
  TempDir dir;
  const fs::path plan = dir / "plan";
  fs::copy(kPlan, plan, fs::copy_options::recursive);
  ASSERT_EQ(
      gaitlab(dir, "replay --plan " + plan.string() + " --out " + (dir / "r").string()).status, 0);
  fs::create_directory_symlink(dir / "r", dir / "link");
  {
    const OutputLock held(real_output_path(dir / "r"), dir / "r");
    expect_refused(
        gaitlab(dir, "replay --plan " + plan.string() + " --out " + (dir / "link").string()),
        "another gaitlab run is writing it", "link");
  }
  ASSERT_EQ(
      gaitlab(dir, "replay --plan " + plan.string() + " --out " + (dir / "link").string()).status,
      0);
  EXPECT_TRUE(fs::is_symlink(dir / "link"));
  EXPECT_TRUE(fs::exists(dir / "r" / "replay.json"));
}

// D11: an empty --out said "cannot write : ..."; --events equal to --out
// exited 1 after writing; --out . said "Device or resource busy" and left
// a lock file. Each is refused before any work, naming what to do.
TEST(OutputSafety, D11OutputsThatCannotBeAResultAreNamed) {
  TempDir dir;
  const std::string k = (dir / "k.csv").string(), t = (dir / "t.csv").string();
  ASSERT_EQ(gaitlab(dir, "sample --out " + k).status, 0);
  ASSERT_EQ(gaitlab(dir, "inverse --in " + k + " --out " + t).status, 0);
  expect_refused(gaitlab(dir, "sample --out ''"), "name is empty", "empty --out");
  const std::string o = (dir / "o.csv").string();
  expect_refused(gaitlab(dir, "simulate --torques " + t + " --out " + o + " --events " + o),
                 "named for two of the run's outputs", "--events = --out");
  EXPECT_FALSE(fs::exists(o));
  expect_refused(test::shell(dir, "cd " + dir.path().string() + " && " + GAITLAB_EXECUTABLE +
                                      " optimize --max-evals 5 --out ."),
                 "is or holds the working directory", "--out .");
  EXPECT_FALSE(fs::exists(dir / "..lock"));
}

}  // namespace
}  // namespace gaitlab
