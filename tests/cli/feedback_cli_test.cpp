// gaitlab replay and gaitlab simulate with --feedback, end to end.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/json_file.hpp"
#include "support/gaitlab_command.hpp"

namespace gaitlab {
namespace {

using test::CommandResult;
using test::gaitlab;
using test::lines;
using test::read_text;
using test::TempDir;
using test::write_text;

TEST(CliFeedback, ReplayAndSimulateCloseTheLoopAndSayHow) {
  TempDir dir;
  const std::string plan = (dir / "plan").string();
  CommandResult r = gaitlab(dir, "optimize --out " + plan);
  ASSERT_EQ(r.status, 0) << r.err;

  // Open loop: the record has no feedback, as before.
  r = gaitlab(dir, "replay --plan " + plan + " --input sampled --out " + (dir / "open").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const Json open = Json::parse(read_text(dir / "open" / "replay.json"));
  EXPECT_FALSE(open.contains("feedback"));
  EXPECT_FALSE(open["record"]["settings"]["replay"].contains("feedback"));

  // Computed torque around the sampled torques holds the step; the record
  // says the law and the loop's share of the torque.
  r = gaitlab(dir, "replay --plan " + plan +
                       " --input sampled --feedback computed_torque --omega 15 --delay 0.02 "
                       "--torque-limit 1000 --out " +
                       (dir / "closed").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const Json closed = Json::parse(read_text(dir / "closed" / "replay.json"));
  EXPECT_EQ(closed["record"]["settings"]["replay"]["feedback"]["law"], "computed_torque");
  EXPECT_EQ(closed["record"]["settings"]["replay"]["feedback"]["delay_s"], 0.02);
  EXPECT_GT(closed["feedback"]["torque_share"].get<double>(), 0.0);
  EXPECT_LT(closed["deviation"]["max_angle_deg"].get<double>(),
            open["deviation"]["max_angle_deg"].get<double>());
  EXPECT_EQ(closed["simulation"]["status"], "completed");
  EXPECT_EQ(closed["record"]["settings"]["replay"]["feedback"]["tolerance_factor"], 1.0);

  // --loop-tolerance loosens the loop's integration: fewer steps, the factor
  // in the record.
  r = gaitlab(dir, "replay --plan " + plan +
                       " --input sampled --feedback computed_torque --omega 15 --delay 0.02 "
                       "--torque-limit 1000 --loop-tolerance 100 --out " +
                       (dir / "loose").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const Json loose = Json::parse(read_text(dir / "loose" / "replay.json"));
  EXPECT_EQ(loose["record"]["settings"]["replay"]["feedback"]["tolerance_factor"], 100.0);
  EXPECT_LT(loose["simulation"]["stats"]["steps"].get<double>(),
            closed["simulation"]["stats"]["steps"].get<double>());

  // simulate tracks a plan given with --plan.
  const std::string torques = (dir / "open" / "replay.csv").string();
  r = gaitlab(dir, "simulate --torques " + torques + " --feedback pd --omega 10 --plan " + plan +
                       " --out " + (dir / "sim.csv").string());
  EXPECT_EQ(r.status, 0) << r.err;

  // Bad input: one line naming the option, exit 2.
  for (const std::string& bad :
       {"replay --plan " + plan + " --omega 5", "replay --plan " + plan + " --feedback pid",
        "replay --plan " + plan + " --feedback pd --delay 2",
        "replay --plan " + plan + " --feedback pd --loop-tolerance 0",
        "replay --plan " + plan + " --feedback pd --loop-tolerance nan",
        "replay --plan " + plan + " --feedback pd --method bdf --iteration newton",
        "simulate --torques " + torques + " --feedback pd --out " + (dir / "x.csv").string()}) {
    r = gaitlab(dir, bad);
    EXPECT_NE(r.status, 0) << bad;
    EXPECT_EQ(lines(r.err), 1) << bad << ": " << r.err;
  }
}

TEST(CliFeedback, AClosedLoopStudyMergesToTheWholeStudy) {
  // Shards of a study with a closed-loop arm (sensor noise drawn per trial)
  // merge to the unsharded files byte for byte, whichever shard holds which
  // arm's trials; a bad feedback key is named with its file and section.
  TempDir dir;
  const std::string plan = (dir / "plan").string();
  ASSERT_EQ(gaitlab(dir, "optimize --out " + plan).status, 0);
  const std::string study = (dir / "fb.ini").string();
  const std::string text =
      "[study]\nplan = " + plan +
      "\nlevels = 0.01\ntrials = 3\nseed = 2\ninput = sampled\n\n[arm.open]\nside = direct\n"
      "torque-noise = 1\n\n[arm.closed]\nside = direct\ntorque-noise = 1\nfeedback = pd\n"
      "omega = 20\nsensor-noise = 0.05\ntorque-limit = 2000\n";
  write_text(study, text);
  ASSERT_EQ(gaitlab(dir, "study " + study + " --out " + (dir / "whole").string()).status, 0);
  for (const char* shard : {"0/2", "1/2"}) {
    const CommandResult r = gaitlab(dir, "study " + study + " --shard " + shard + " --out " +
                                             (dir / (std::string("p") + shard[0])).string());
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const CommandResult m =
      gaitlab(dir, "merge " + (dir / "p0").string() + " " + (dir / "p1").string() + " --out " +
                       (dir / "m").string());
  ASSERT_EQ(m.status, 0) << m.err;
  for (const char* file : {"trials.csv", "summary.csv"}) {
    EXPECT_EQ(read_text(dir / "m" / file), read_text(dir / "whole" / file)) << file;
  }
  const std::string summary = read_text(dir / "whole" / "summary.csv");
  EXPECT_NE(summary.find("closed,direct,0.01,feedback_torque_share,3,"), std::string::npos);
  const Json record = Json::parse(read_text(dir / "whole" / "study.json"));
  EXPECT_EQ(record["record"]["settings"]["study"]["arms"][1]["feedback"]["law"], "pd");

  // The study's figures include one trial open and closed loop.
  const CommandResult plot =
      gaitlab(dir, "plot " + (dir / "whole").string() + " --out " + (dir / "f").string());
  ASSERT_EQ(plot.status, 0) << plot.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "f" / "study_whole_open_closed.gp"));

  write_text(dir / "bad.ini", text + "zeta = -1\n");
  const CommandResult bad =
      gaitlab(dir, "study " + (dir / "bad.ini").string() + " --out " + (dir / "bad").string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_EQ(lines(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find("arm.closed"), std::string::npos) << bad.err;
}

TEST(CliFeedback, AGainScanWritesItsWindowAndJoinsThePairedTable) {
  TempDir dir;
  const std::string plan = (dir / "plan").string();
  ASSERT_EQ(gaitlab(dir, "optimize --out " + plan).status, 0);
  const std::string study = "[study]\nplan = " + plan +
                            "\nlevels = 0.01\ntrials = 4\nseed = 2\ninput = sampled\n\n"
                            "[arm.noise]\nside = direct\ntorque-noise = 1\n\n";
  write_text(dir / "paired.ini", study + "[arm.spline]\nside = inverse\ndifferentiate = spline\n");
  // On the default plan omega = 1 rad/s falls and 40 holds: one bisection.
  write_text(dir / "scan.ini", study +
                                   "[scan]\nfeedback = pd\nomegas = 1, 40\ndelays = 0\n"
                                   "criterion = fall\nbisection-steps = 1\n");
  ASSERT_EQ(
      gaitlab(dir, "study " + (dir / "paired.ini").string() + " --out " + (dir / "paired").string())
          .status,
      0);
  const std::string scan =
      "gain-scan " + (dir / "scan.ini").string() + " --out " + (dir / "scan").string();
  for (int run = 0; run < 2; ++run) {  // the second replaces the first
    const CommandResult r = gaitlab(dir, scan);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const Json record = Json::parse(read_text(dir / "scan" / "scan.json"));
  EXPECT_EQ(record["record"]["settings"]["scan"]["criterion"], "fall");
  EXPECT_EQ(record["run"]["points"], 3);  // two grid points and one bisection
  const std::string window = read_text(dir / "scan" / "window.csv");
  EXPECT_EQ(window.rfind("arm,level,delay_s,least_omega,", 0), 0u) << window;
  // Each window's floor, at its least omega (40: the grid's passing point
  // or the bisection's), with the loop's tolerances.
  const Json& floor = record["windows"][0]["floor"];
  EXPECT_EQ(floor["omega_rad_per_s"], record["windows"][0]["least_omega"]);
  EXPECT_EQ(floor["rtol"], 1e-9);
  EXPECT_GT(floor["tight_steps"].get<long>(), floor["steps"].get<long>());
  EXPECT_NE(window.find(",floor_omega,floor_deg\n"), std::string::npos) << window;

  CommandResult r =
      gaitlab(dir, "tables " + (dir / "paired").string() + " " + (dir / "scan").string() +
                       " --format csv --out " + (dir / "t").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "t" / "table_feedback_window_scan.csv"));
  const std::string paired = read_text(dir / "t" / "table_paired_paired.csv");
  EXPECT_NE(paired.find("noise: least omega, pd, no delay"), std::string::npos) << paired;

  r = gaitlab(dir, "plot " + (dir / "scan").string() + " --out " + (dir / "f").string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* figure : {"gain_scan_scan_noise_0.01.gp", "gain_scan_scan_noise_least_omega.gp",
                             "gain_scan_scan_noise_feedback_share.gp"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "f" / figure)) << figure;
  }

  // A scan without [scan], or with a bad value there: one line naming it.
  write_text(dir / "bad.ini", study + "[scan]\nfeedback = pd\nomegas = 5, 2\n");
  r = gaitlab(dir, "gain-scan " + (dir / "bad.ini").string() + " --out " + (dir / "b").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("[scan]"), std::string::npos) << r.err;
  r = gaitlab(dir, "gain-scan " + (dir / "paired.ini").string() + " --out " + (dir / "b").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("no [scan] section"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace gaitlab
