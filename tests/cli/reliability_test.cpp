// The defects of the reliability campaign (issue "Reliability: crashes, a
// hang, result sets written as a unit, honest merges"), one test each, named
// after its number there: each bad input ends in exit 1 (a file) or 2 (a
// usage error) with one line naming the input and the bound it broke, or,
// for a diverging run, in exit 0 with its status and its result.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <regex>
#include <string>
#include <thread>

#include "io/json_file.hpp"
#include "io/numeric_csv.hpp"
#include "io/text_csv.hpp"
#include "io/trajectory_csv.hpp"
#include "support/gaitlab_command.hpp"
#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

namespace fs = std::filesystem;
using test::CommandResult;
using test::gaitlab;
using test::gaitlab_within;
using test::lines;
using test::read_text;
using test::TempDir;
using test::write_text;

// A plan any command can read: the report fixtures' optimum.
const fs::path kPlan = fs::path(GAITLAB_SOURCE_DIR) / "tests/report/fixtures/plan";

// The plan with its duration replaced, as DIR/summary.json.
fs::path plan_with_duration(const TempDir& dir, const std::string& name, double duration) {
  Json summary = read_json_file(kPlan / "summary.json");
  summary["plan"]["duration"] = duration;
  fs::create_directories(dir / name);
  write_text(dir / name / "summary.json", summary.dump());
  return dir / name;
}

// One line, naming `what`.
void expect_one_line_naming(const CommandResult& r, const std::string& what) {
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

// A kinematics file and its inverse-dynamics torques, for simulate.
void sample_torques(const TempDir& dir) {
  ASSERT_EQ(gaitlab(dir, "sample --out " + (dir / "k.csv").string()).status, 0);
  ASSERT_EQ(gaitlab(dir, "inverse --in " + (dir / "k.csv").string() + " --out " +
                             (dir / "t.csv").string())
                .status,
            0);
}

TEST(Reliability, Defect1APlanOfHugeDurationIsRefusedNotACrash) {
  TempDir dir;
  for (double duration : {1e308, 1e10}) {
    const fs::path plan = plan_with_duration(dir, "plan", duration);
    CommandResult r = gaitlab(
        dir, "replay --plan " + plan.string() + " --input sampled --out " + (dir / "r").string());
    EXPECT_EQ(r.status, 1);
    expect_one_line_naming(r, (plan / "summary.json").string() + ": plan: duration");
    EXPECT_NE(r.err.find("lies outside 0.001 .. 100 s"), std::string::npos) << r.err;
    write_text(dir / "s.ini", "[study]\nplan = " + plan.string() +
                                  "\nlevels = 0\ninput = sampled\n[arm.a]\nside = direct\n");
    r = gaitlab(dir, "study " + (dir / "s.ini").string() + " --out " + (dir / "s").string());
    EXPECT_EQ(r.status, 1);
    expect_one_line_naming(r, "summary.json: plan: duration");
  }
}

TEST(Reliability, Defect2SimulateRateIsBounded) {
  TempDir dir;
  sample_torques(dir);
  const CommandResult r = gaitlab(dir, "simulate --torques " + (dir / "t.csv").string() +
                                           " --rate 1e12 --out " + (dir / "s.csv").string());
  EXPECT_EQ(r.status, 2);
  expect_one_line_naming(r, "--rate gives more than 10^7 output samples");
  EXPECT_FALSE(fs::exists(dir / "s.csv"));
}

TEST(Reliability, Defect3BoostPlaceholdersAreRefusedNotAHang) {
  TempDir dir;
  CommandResult r =
      gaitlab_within(dir, 20, "optimize --speed %value% --out " + (dir / "o").string());
  EXPECT_EQ(r.status, 2);
  expect_one_line_naming(r, "--speed");
  r = gaitlab_within(dir, 20, "inverse --%canonical_option% 3");
  EXPECT_EQ(r.status, 2);
  expect_one_line_naming(r, "unrecognised option");
  write_text(dir / "c.ini", "[optimize]\nspeed = %value%\n");
  r = gaitlab_within(
      dir, 20, "--config " + (dir / "c.ini").string() + " optimize --out " + (dir / "o").string());
  EXPECT_EQ(r.status, 1);
  expect_one_line_naming(r, (dir / "c.ini").string());
  sample_torques(dir);
  write_text(dir / "p.ini", "[model]\nM1 = %value%\n");
  r = gaitlab_within(dir, 20,
                     "inverse --in " + (dir / "k.csv").string() + " --out " +
                         (dir / "i.csv").string() + " --params " + (dir / "p.ini").string());
  EXPECT_EQ(r.status, 1);
  expect_one_line_naming(r, (dir / "p.ini").string() + ": the argument");
  write_text(dir / "s.ini", "[study]\nplan = " + kPlan.string() +
                                "\nlevels = 0\nseed = %value%\n[arm.a]\nside = direct\n");
  r = gaitlab_within(dir, 20,
                     "study " + (dir / "s.ini").string() + " --out " + (dir / "s").string());
  EXPECT_EQ(r.status, 1);
  expect_one_line_naming(r, (dir / "s.ini").string() + ": [study] seed must be a whole number");
}

// However late the kill, OUT holds one whole set: the old one or the new.
TEST(Reliability, Defect4AKilledStudyLeavesTheOldSetOrTheNewWhole) {
  TempDir dir;
  const auto study = [&](int trials) {
    write_text(dir / "s.ini", "[study]\nplan = " + kPlan.string() +
                                  "\nlevels = 0, 1\ntrials = " + std::to_string(trials) +
                                  "\n[arm.noise]\nside = inverse\nangle-noise = 0.01\n");
    return "study " + (dir / "s.ini").string() + " --threads 1 --out " + (dir / "out").string();
  };
  ASSERT_EQ(gaitlab(dir, study(2)).status, 0);
  const auto whole_set = [&] {
    const Json j = read_json_file(dir / "out" / "study.json");
    const TextTable trials = read_text_csv(dir / "out" / "trials.csv");
    EXPECT_EQ(j["run"]["trials"].get<std::size_t>(), trials.rows.size());
    return trials.rows.size();
  };
  EXPECT_EQ(whole_set(), 4u);
  // A long run killed with SIGKILL at several moments of its life.
  for (int delay_ms : {50, 300, 1000}) {
    const std::string command = std::string(GAITLAB_EXECUTABLE) + " " + study(20000) +
                                " >/dev/null 2>&1 & echo $! > " + (dir / "pid").string();
    ASSERT_EQ(std::system(command.c_str()), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    const pid_t pid = std::stoi(read_text(dir / "pid"));
    ::kill(pid, SIGKILL);
    for (int i = 0; i < 100 && ::kill(pid, 0) == 0; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    const std::size_t rows = whole_set();
    EXPECT_TRUE(rows == 4u || rows == 40000u) << rows;
  }
  // The next run cleans what the killed ones left beside OUT.
  ASSERT_EQ(gaitlab(dir, study(1)).status, 0);
  EXPECT_EQ(whole_set(), 2u);
  for (const auto& e : fs::directory_iterator(dir.path())) {
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

TEST(Reliability, Defect5MergeChecksPlansIndicesAndShards) {
  TempDir dir;
  write_text(dir / "s.ini", "[study]\nplan = " + kPlan.string() +
                                "\nlevels = 0, 1\ntrials = 2\n"
                                "[arm.noise]\nside = inverse\nangle-noise = 0.01\n");
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(gaitlab(dir, "study " + (dir / "s.ini").string() + " --shard " + std::to_string(i) +
                               "/2 --out " + (dir / ("part" + std::to_string(i))).string())
                  .status,
              0);
  }
  const std::string part0 = (dir / "part0").string(), part1 = (dir / "part1").string();
  const auto merge = [&](const std::string& parts) {
    return gaitlab(dir, "merge " + parts + " --out " + (dir / "merged").string());
  };
  // The same plan by another path is the same plan: by content.
  // (A study file of the same name elsewhere: the name is the study's.)
  fs::create_directories(dir / "elsewhere");
  write_text(dir / "elsewhere" / "s.ini",
             std::regex_replace(read_text(dir / "s.ini"), std::regex("plan = .*"),
                                "plan = " + (kPlan / ".." / "plan").string()));
  ASSERT_EQ(gaitlab(dir, "study " + (dir / "elsewhere" / "s.ini").string() + " --shard 1/2 --out " +
                             (dir / "part1_by_another_path").string())
                .status,
            0);
  CommandResult r = merge(part0 + " " + (dir / "part1_by_another_path").string());
  EXPECT_EQ(r.status, 0) << r.err;
  // A missing shard is an error, unless asked for.
  r = merge(part0);
  EXPECT_EQ(r.status, 1);
  expect_one_line_naming(r, "shard(s) 1/2 missing");
  r = merge(part0 + " --allow-incomplete");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_json_file(dir / "merged" / "study.json")["run"]["missing_shards"],
            Json::array({1}));
  // A duplicate shard.
  r = merge(part0 + " " + part0 + " " + part1);
  EXPECT_EQ(r.status, 1);
  expect_one_line_naming(r, "shard 0/2 again");
  // Out-of-range indices, refused before any cast to int.
  const std::string trials = read_text(dir / "part1" / "trials.csv");
  const std::pair<const char*, const char*> bad_cells[] = {
      {"level_index", "99"}, {"level_index", "-1"}, {"level_index", "1e300"}, {"trial", "1e19"}};
  for (const auto& [column, value] : bad_cells) {
    TextTable t = read_text_csv(dir / "part1" / "trials.csv");
    t.rows[0][t.column(column)] = value;
    write_text_csv(dir / "part1" / "trials.csv", t);
    r = merge(part0 + " " + part1);
    EXPECT_EQ(r.status, 1) << column << " = " << value;
    expect_one_line_naming(r, (dir / "part1" / "trials.csv").string() + ": data row 1");
    write_text(dir / "part1" / "trials.csv", trials);
  }
  // A header-only part.
  write_text(dir / "part1" / "trials.csv", trials.substr(0, trials.find('\n') + 1));
  r = merge(part0 + " " + part1);
  EXPECT_EQ(r.status, 1);
  expect_one_line_naming(r, "holds no trials");
  // A part of another plan (the plan re-optimised in place).
  write_text(dir / "part1" / "trials.csv", trials);
  Json other = read_json_file(dir / "part1" / "study.json");
  other["record"]["inputs"][1]["sha1"] = std::string(40, '0');
  write_text(dir / "part1" / "study.json", other.dump());
  r = merge(part0 + " " + part1);
  EXPECT_EQ(r.status, 1);
  expect_one_line_naming(r, "a different plan (by content)");
}

TEST(Reliability, Defect6ADivergingRunIsAResult) {
  TempDir dir;
  sample_torques(dir);
  // Bodies of 1e-300 kg under the motion's torques: the accelerations
  // overflow at the first step. (A torque of 1e300 N m did this once; the
  // reader now refuses it, issue 35 D7.)
  write_text(dir / "light.ini",
             "[model]\nM1 = 1e-300\nM2 = 1e-300\nM3 = 1e-300\nM4 = 1e-300\nM6 = 1e-300\n"
             "I1 = 1e-300\nI2 = 1e-300\nI3 = 1e-300\nI4 = 1e-300\nI6 = 1e-300\n");
  const CommandResult r =
      gaitlab(dir, "simulate --torques " + (dir / "t.csv").string() + " --params " +
                       (dir / "light.ini").string() + " --out " + (dir / "s.csv").string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("simulate: diverged"), std::string::npos) << r.out;
  // Written up to the last finite state (the CSV reader refuses anything
  // else; the schema's reader would also refuse its accelerations of
  // 1e301, beyond its ranges).
  const NumericTable written = read_numeric_csv(dir / "s.csv");
  EXPECT_GE(written.row_count(), 1u);
  EXPECT_EQ(written.row(0)[0], 0.0);
  EXPECT_EQ(read_json_file(dir / "s.json")["simulation"]["status"], "diverged");
}

TEST(Reliability, Defect7BadFilesDoNotPassAsEmpty) {
  TempDir dir;
  sample_torques(dir);
  const std::string inverse =
      "inverse --in " + (dir / "k.csv").string() + " --out " + (dir / "i.csv").string();
  CommandResult r = gaitlab(dir, inverse + " --params " + dir.path().string());
  EXPECT_EQ(r.status, 1);
  expect_one_line_naming(r, dir.path().string() + ": is a directory, not a regular file");
  r = gaitlab(dir, "--config " + dir.path().string() + " " + inverse);
  EXPECT_EQ(r.status, 1);
  expect_one_line_naming(r, dir.path().string() + ": is a directory, not a regular file");
  write_text(dir / "typo.ini", "[modle]\nM1 = 9\n");
  r = gaitlab(dir, inverse + " --params " + (dir / "typo.ini").string());
  EXPECT_EQ(r.status, 1);
  expect_one_line_naming(r, (dir / "typo.ini").string() + ": no [model] section");
  write_text(dir / "binary.ini", std::string("\x7f"
                                             "ELF\x02\x01\x01\0\0\0",
                                             10));
  r = gaitlab(dir, inverse + " --params " + (dir / "binary.ini").string());
  EXPECT_EQ(r.status, 1);
  expect_one_line_naming(r, (dir / "binary.ini").string() + ": no [model] section");
  EXPECT_FALSE(fs::exists(dir / "i.csv"));
}

// Each size with its limit in the message, refused before allocating: with
// the campaign's values these ran for up to a minute into std::bad_alloc.
TEST(Reliability, Defect8SizesAreBoundedWithTheLimitInTheMessage) {
  TempDir dir;
  sample_torques(dir);
  const std::string plan = " --plan " + kPlan.string() + " --out " + (dir / "r").string();
  const std::string in = " --in " + (dir / "k.csv").string() + " --out " + (dir / "i.csv").string();
  const std::pair<std::string, std::string> cases[] = {
      {"replay --points 100000000" + plan, "--points must be in 2 .. 1000000"},
      {"replay --input sampled --fs 1e9" + plan, "--fs must lie in (0, 100000] Hz"},
      {"optimize --intervals 1000000000 --out " + (dir / "o").string(),
       "--intervals must be at most 10000"},
      {"optimize --samples 100000000 --out " + (dir / "o").string(),
       "--samples must be in 2..1000000"},
      {"inverse --end-extension 1000000000" + in, "--end-extension must be in 0 .. 100000"},
      {"sample --duration 1e9 --out " + (dir / "x.csv").string(),
       "more than the limit of 10000000"},
  };
  for (const auto& [args, limit] : cases) {
    const CommandResult r = gaitlab_within(dir, 20, args);
    EXPECT_EQ(r.status, 2) << args;
    expect_one_line_naming(r, limit);
  }
  write_text(dir / "s.ini",
             "[study]\nplan = " + kPlan.string() + "\nlevels = 0\n[arm.a]\nside = direct\n");
  const std::string study = "study " + (dir / "s.ini").string() + " --out " + (dir / "s").string();
  // 2^31 - 1 trials stream (memory does not grow with them), but their
  // files would take ~9 TB: refused before the first trial.
  CommandResult r = gaitlab_within(dir, 20, study + " --trials 2147483647");
  EXPECT_EQ(r.status, 2);
  expect_one_line_naming(r, "MiB free on the disk of");
  for (const char* key : {"fs = 1e9", "points = 100000000"}) {
    write_text(dir / "s.ini", "[study]\nplan = " + kPlan.string() + "\nlevels = 0\n" + key +
                                  "\n[arm.a]\nside = direct\n");
    r = gaitlab_within(dir, 20, study);
    EXPECT_EQ(r.status, 1) << key;
    expect_one_line_naming(r, (dir / "s.ini").string() + ": [study]");
  }
  write_text(dir / "s.ini",
             "[study]\nplan = " + kPlan.string() +
                 "\nlevels = 0\n[arm.a]\nside = inverse\nend-extension = 1000000000\n");
  r = gaitlab_within(dir, 20, study);
  EXPECT_EQ(r.status, 1);
  expect_one_line_naming(r, (dir / "s.ini").string() + ": [arm.a]");
}

// The duplicate check holds every name once (it compared each with all the
// others: 40,000 columns took 17 s); a wide header still finds its
// duplicate, and a wide file reads.
TEST(Reliability, Defect9AWideHeaderIsCheckedInOnePass) {
  TempDir dir;
  std::string header = "t";
  for (int i = 0; i < 200000; ++i) header += ",c" + std::to_string(i);
  std::string row = "0";
  for (int i = 0; i < 200000; ++i) row += ",0";
  write_text(dir / "wide.csv", header + "\n" + row + "\n");
  EXPECT_EQ(read_numeric_csv(dir / "wide.csv").columns.size(), 200001u);
  write_text(dir / "dup.csv", header + ",c199999\n");
  EXPECT_EQ(test::error_of([&] { read_numeric_csv(dir / "dup.csv"); }),
            (dir / "dup.csv").string() + ":1: column 'c199999' appears twice in the header");
  write_text(dir / "dup_text.csv", header + ",c199999\n");
  EXPECT_NE(test::error_of([&] { read_text_csv(dir / "dup_text.csv"); }).find("appears twice"),
            std::string::npos);
}

TEST(Reliability, Defect10ExitCodesAndMessagesNameTheInput) {
  TempDir dir;
  sample_torques(dir);
  const std::string t = (dir / "t.csv").string(), k = (dir / "k.csv").string();
  // A one-row torque file: the file's error, exit 1.
  const std::string torques = read_text(dir / "t.csv");
  write_text(dir / "one.csv", torques.substr(0, torques.find('\n', torques.find('\n') + 1) + 1));
  CommandResult r = gaitlab(dir, "simulate --torques " + (dir / "one.csv").string() + " --out " +
                                     (dir / "s.csv").string());
  EXPECT_EQ(r.status, 1);
  expect_one_line_naming(r, (dir / "one.csv").string() + ": a torque table needs at least 2");
  // The cutoff the user gave, not the double pass's corrected one.
  r = gaitlab(dir, "inverse --in " + k + " --out " + (dir / "i.csv").string() +
                       " --differentiate butterworth --cutoff 80");
  EXPECT_EQ(r.status, 2);
  expect_one_line_naming(r,
                         "Butterworth cutoff 80 Hz must lie between 0 and half the sampling "
                         "rate (50 Hz)");
  // A UTF-8 byte-order mark is read past.
  write_text(dir / "bom.csv", "\xEF\xBB\xBF" + torques);
  r = gaitlab(dir, "simulate --torques " + (dir / "bom.csv").string() + " --out " +
                       (dir / "bom_sim.csv").string());
  EXPECT_EQ(r.status, 0) << r.err;
  // Counts and seeds as the user wrote them, not wrapped around.
  r = gaitlab(dir, "optimize --threads -1 --out " + (dir / "o").string());
  EXPECT_EQ(r.status, 2);
  expect_one_line_naming(r, "--threads must be a whole number 0 (all cores) .. 1024, not '-1'");
  write_text(dir / "s.ini", "[study]\nplan = " + kPlan.string() +
                                "\nlevels = 0\nseed = -1\n[arm.a]\nside = direct\n");
  r = gaitlab(dir, "study " + (dir / "s.ini").string() + " --out " + (dir / "st").string());
  EXPECT_EQ(r.status, 1);
  expect_one_line_naming(r, "[study] seed must be a whole number 0 .. 18446744073709551615");
  r = gaitlab(dir, "simulate --torques " + t + " --atol inf --out " + (dir / "s.csv").string());
  EXPECT_EQ(r.status, 2);
  expect_one_line_naming(r, "--atol must be in 1e-20 .. 1");
  r = gaitlab(dir, "simulate --torques " + t + " --stop-on '' --out " + (dir / "s.csv").string());
  EXPECT_EQ(r.status, 2);
  expect_one_line_naming(r, "--stop-on must list events, or say none");
  // A failed write leaves none of the set behind.
  r = gaitlab(dir, "simulate --torques " + t + " --events " + dir.path().string() + " --out " +
                       (dir / "s.csv").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(fs::exists(dir / "s.csv"));
  r = gaitlab(dir, "optimize --tf 1e9 --out " + (dir / "o").string());
  EXPECT_EQ(r.status, 2);
  expect_one_line_naming(r, "--tf must lie within --tf-bounds");
  EXPECT_FALSE(fs::exists(dir / "o"));
  // plot on a sweep: nothing to draw is an error, not an empty success.
  const fs::path fixtures = fs::path(GAITLAB_SOURCE_DIR) / "tests/report/fixtures";
  r = gaitlab(dir, "plot " + (fixtures / "sweep").string() + " --out " + (dir / "f").string());
  EXPECT_EQ(r.status, 1);
  expect_one_line_naming(r, "a speed sweep has no figures");
  // A JSON file's missing key, named with the file and without nlohmann's tag.
  fs::create_directories(dir / "broken");
  Json summary = read_json_file(kPlan / "summary.json");
  summary.erase("result");
  write_text(dir / "broken" / "summary.json", summary.dump());
  r = gaitlab(dir, "tables " + (dir / "broken").string());
  EXPECT_EQ(r.status, 1);
  expect_one_line_naming(r,
                         (dir / "broken" / "summary.json").string() + ": key 'result' not found");
  EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace gaitlab

namespace gaitlab {
namespace {

TEST(Reliability, EveryCommandsResultIsReplacedByItsNextRun) {
  // A second run onto the same --out replaces the earlier set (what `make
  // demo` does on its second run); it is refused only for a directory that
  // holds no gaitlab result. sensitivity and export-opensim were once
  // missing from the records a result directory is known by.
  TempDir dir;
  const std::string plan = (dir / "plan").string();
  ASSERT_EQ(gaitlab(dir, "optimize --out " + plan).status, 0);
  for (const std::string& command :
       {"sensitivity --plan " + plan + " --out " + (dir / "s").string(),
        "export-opensim --plan " + plan + " --out " + (dir / "o").string(),
        "replay --plan " + plan + " --out " + (dir / "r").string(), "optimize --out " + plan}) {
    for (int run = 0; run < 2; ++run) {
      const CommandResult r = gaitlab(dir, command);
      EXPECT_EQ(r.status, 0) << command << " (run " << run + 1 << "): " << r.err;
    }
  }
}

}  // namespace
}  // namespace gaitlab
