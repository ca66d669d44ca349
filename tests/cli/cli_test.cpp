// The gaitlab executable as a user meets it: exit statuses, one-line errors,
// help, config files, and files written whole or not at all.
#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>
#include <string>

#include "io/json_file.hpp"
#include "io/numeric_csv.hpp"
#include "io/result_record.hpp"
#include "io/text_csv.hpp"
#include "io/trajectory_csv.hpp"
#include "model/dynamics.hpp"
#include "model/units.hpp"
#include "support/gaitlab_command.hpp"
#include "support/temp_dir.hpp"
#include "trajectory/sample_motion.hpp"

namespace gaitlab {
namespace {

using test::read_text;
using test::TempDir;
using test::write_text;

using test::CommandResult;
using test::gaitlab;
using test::lines;

TEST(Cli, HelpListsTheCommands) {
  TempDir dir;
  const CommandResult r = gaitlab(dir, "--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("inverse"), std::string::npos);
  EXPECT_NE(r.out.find("sample"), std::string::npos);
  EXPECT_NE(r.out.find("--config"), std::string::npos);
}

TEST(Cli, CommandHelpListsOptionsWithDefaults) {
  TempDir dir;
  const CommandResult r = gaitlab(dir, "sample --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--rate arg (=100)"), std::string::npos) << r.out;
  EXPECT_NE(gaitlab(dir, "inverse --help").out.find("--params"), std::string::npos);
}

TEST(Cli, NoCommandIsAUsageError) {
  TempDir dir;
  EXPECT_EQ(gaitlab(dir, "").status, 2);
}

TEST(Cli, UnknownCommandAndOptionGiveOneLineAndStatusTwo) {
  TempDir dir;
  CommandResult r = gaitlab(dir, "frobnicate");
  EXPECT_EQ(r.status, 2);
  // One line naming the input and listing the commands.
  EXPECT_EQ(
      r.err.rfind("gaitlab: unknown command 'frobnicate' (commands: export-opensim, gain-scan, "
                  "inverse, merge, ",
                  0),
      0u)
      << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  for (const char* c :
       {"optimize", "plot", "replay", "sample", "simulate", "study", "sweep", "tables"}) {
    EXPECT_NE(r.err.find(c), std::string::npos) << c;
  }
  r = gaitlab(dir, "sample --out x.csv --bogus 3");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("bogus"), std::string::npos) << r.err;
  r = gaitlab(dir, "sample --out x.csv --rate fast");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("rate"), std::string::npos) << r.err;
  r = gaitlab(dir, "inverse --out x.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("'--in' is required"), std::string::npos) << r.err;
}

TEST(Cli, SampleThenInverseGivesTheModelsTorquesAtFullPrecision) {
  TempDir dir;
  const auto kin = dir / "kin.csv";
  const auto out = dir / "out.csv";
  ASSERT_EQ(gaitlab(dir, "sample --out " + kin.string()).status, 0);
  const CommandResult r = gaitlab(dir, "inverse --in " + kin.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = read_text(out);
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "t,th1,th2,th3,th4,th6,thd1,thd2,thd3,thd4,thd6,thdd1,thdd2,thdd3,thdd4,thdd6,"
            "T1,T2,T3,T4,T6,X1,X2,Y1,Ytoe,Fx0,Fy0,CoP0");
  // Bit-identical to the library on the same motion: nothing lost in the files.
  const Trajectory written = read_trajectory_csv(out);
  const Kinematics motion = sample_motion({});
  ASSERT_EQ(written.size(), motion.size());
  const FiveLinkModel model;
  for (std::size_t i = 0; i < motion.size(); ++i) {
    EXPECT_EQ(written[i].torque, inverse_dynamics(model, motion[i].q, motion[i].qd, motion[i].qdd));
  }
}

TEST(Cli, InverseWritesTheSameBytesOnOneThreadAndOnAll) {
  // 10,001 rows (3 MB): the reader splits it, and the writer's blocks are
  // shared, so any dependence on the threads would show in the bytes.
  TempDir dir;
  const auto kin = dir / "kin.csv";
  ASSERT_EQ(gaitlab(dir, "sample --duration 10 --rate 1000 --out " + kin.string()).status, 0);
  for (const char* method : {"", " --differentiate butterworth"}) {
    std::string first;
    for (const char* threads : {"1", "3", "0"}) {
      const auto out = dir / ("out" + std::string(threads) + ".csv");
      const CommandResult r = gaitlab(dir, "inverse --in " + kin.string() + " --out " +
                                               out.string() + method + " --threads " + threads);
      ASSERT_EQ(r.status, 0) << r.err;
      if (first.empty()) first = read_text(out);
      EXPECT_EQ(read_text(out), first) << method << " threads " << threads;
      EXPECT_EQ(read_json_file(dir / ("out" + std::string(threads) + ".json"))["record"]["inputs"],
                read_json_file(dir / "out1.json")["record"]["inputs"]);
    }
  }
  const CommandResult bad = gaitlab(
      dir, "inverse --in " + kin.string() + " --out " + (dir / "o.csv").string() + " --threads -1");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(lines(bad.err), 1) << bad.err;
  EXPECT_NE(bad.err.find("threads"), std::string::npos) << bad.err;
}

TEST(Cli, MalformedInputIsRefusedWithItsLineAndNoOutput) {
  TempDir dir;
  const auto kin = dir / "kin.csv";
  const auto out = dir / "out.csv";
  ASSERT_EQ(gaitlab(dir, "sample --out " + kin.string()).status, 0);
  std::string text = read_text(kin);
  const auto third_line = text.find('\n', text.find('\n') + 1) + 1;
  text[text.find(',', third_line) + 1] = 'x';  // corrupt th1 of data row 2
  write_text(kin, text);
  const CommandResult r = gaitlab(dir, "inverse --in " + kin.string() + " --out " + out.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(kin.string() + ":3: column 'th1'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(Cli, ConfigFileGivesOptionsAndTheCommandLineWins) {
  TempDir dir;
  write_text(dir / "exp.ini", "[sample]\nout = " + (dir / "from_config.csv").string() +
                                  "\nrate = 10\n[inverse]\nin = unused.csv\n");
  CommandResult r = gaitlab(dir, "--config " + (dir / "exp.ini").string() + " sample");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_kinematics_csv(dir / "from_config.csv").size(), 11u);
  // A global option may follow the command; the command line overrides the file.
  r = gaitlab(dir, "sample --rate 20 --config " + (dir / "exp.ini").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_kinematics_csv(dir / "from_config.csv").size(), 21u);
}

TEST(Cli, UnknownConfigKeyIsNamed) {
  TempDir dir;
  write_text(dir / "exp.ini", "[sample]\nout = x.csv\nrat = 10\n");
  const CommandResult r = gaitlab(dir, "--config " + (dir / "exp.ini").string() + " sample");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("[sample] rat: not an option of [sample]"), std::string::npos) << r.err;
}

TEST(Cli, InvalidParameterFileIsNamedWithTheKey) {
  TempDir dir;
  const auto kin = dir / "kin.csv";
  ASSERT_EQ(gaitlab(dir, "sample --out " + kin.string()).status, 0);
  write_text(dir / "p.ini", "[model]\nM4 = -3\n");
  const CommandResult r =
      gaitlab(dir, "inverse --in " + kin.string() + " --out " + (dir / "o.csv").string() +
                       " --params " + (dir / "p.ini").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err,
            "gaitlab inverse: " + (dir / "p.ini").string() + ": model.M4 = -3: must be positive\n");
}

TEST(Cli, ModelSectionOfTheConfigFileIsUsed) {
  TempDir dir;
  const auto kin = dir / "kin.csv";
  ASSERT_EQ(gaitlab(dir, "sample --out " + kin.string()).status, 0);
  write_text(dir / "exp.ini", "[model]\ng = 0\n");
  ASSERT_EQ(gaitlab(dir, "--config " + (dir / "exp.ini").string() + " inverse --in " +
                             kin.string() + " --out " + (dir / "o.csv").string())
                .status,
            0);
  ModelParameters weightless;
  weightless.g = 0;
  const Trajectory written = read_trajectory_csv(dir / "o.csv");
  // Row 50 is far from upright, where gravity loads every joint.
  const KinematicSample s = sample_motion({})[50];
  EXPECT_EQ(written[50].torque, inverse_dynamics(FiveLinkModel(weightless), s.q, s.qd, s.qdd));
  EXPECT_NE(written[50].torque, inverse_dynamics(FiveLinkModel(), s.q, s.qd, s.qdd));
}

TEST(CliOptimize, WritesTheTrajectoryAndSummary) {
  TempDir dir;
  const CommandResult r = gaitlab(dir, "optimize --starts 2 --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const Trajectory plan = read_trajectory_csv(dir / "out" / "trajectory.csv");
  EXPECT_EQ(plan.size(), 201u);
  const std::string text = read_text(dir / "out" / "trajectory.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "t,th1,th2,th3,th4,th6,thd1,thd2,thd3,thd4,thd6,thdd1,thdd2,thdd3,thdd4,thdd6,"
            "T1,T2,T3,T4,T6,X1,X2,Y1,Ytoe,Fx0,Fy0,CoP0,step,stance_leg,stance_x");
  const Json summary = Json::parse(read_text(dir / "out" / "summary.json"));
  // The record: who made it, how, with what settings.
  const ResultRecord record = read_record(summary, "summary.json");
  EXPECT_EQ(record.command, "optimize");
  EXPECT_EQ(record.command_line.back(), (dir / "out").string());
  EXPECT_EQ(record.seed, 1u);
  EXPECT_EQ(record.settings["problem"]["speed"], 1.8);  // the physiological reading's
  EXPECT_EQ(record.settings["solver"]["name"], "slsqp");
  EXPECT_EQ(record.settings["solver"]["starts"], 2);
  EXPECT_TRUE(record.settings["problem"]["bounds"].contains("acceleration"));
  EXPECT_EQ(summary["result"]["feasible"], true);
  EXPECT_EQ(summary["step"]["tf"].get<double>(), plan.back().t);
  EXPECT_EQ(summary["decision_vector"]["names"].size(), 33u);
  EXPECT_TRUE(summary["step"]["peak_torque"].contains("T6"));
  EXPECT_NE(r.out.find("status converged"), std::string::npos) << r.out;
}

TEST(CliOptimize, AnInfeasibleStepExitsThreeWithOneLine) {
  TempDir dir;
  const CommandResult r =
      gaitlab(dir,
              "optimize --problem velocity_vector_hip_height_path --starts 1 --tf 0.3 "
              "--rate-bounds=-0.5:0.5 --out " +
                  (dir / "out").string());
  EXPECT_EQ(r.status, 3);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("infeasible at v = 2.3 m/s: hip vx(tf) - v"), std::string::npos) << r.err;
  // The infeasible result is still written, whole, for diagnosis.
  EXPECT_EQ(Json::parse(read_text(dir / "out" / "summary.json"))["result"]["status"], "infeasible");
}

TEST(Cli, ABadValueIsUsageOnTheCommandLineAndTheFilesErrorInAConfig) {
  // The rule (README, "Exit status"): typed, a usage error (2); from a file,
  // an error in that file (1), naming it, the section and the key.
  TempDir dir;
  CommandResult r = gaitlab(dir, "optimize --starts 0 --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "gaitlab optimize: --starts must be in 1 .. 10000\n");
  write_text(dir / "c.ini", "[optimize]\nstarts = 0\n");
  r = gaitlab(dir,
              "--config " + (dir / "c.ini").string() + " optimize --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "gaitlab optimize: " + (dir / "c.ini").string() +
                       ": [optimize] starts must be in 1 .. 10000\n");
  // The command line wins over the file, and a good value there is no error.
  r = gaitlab(dir,
              "--config " + (dir / "c.ini").string() + " replay --plan " + (dir / "none").string());
  EXPECT_EQ(r.status, 1) << r.err;  // [replay] has no entries; the plan is missing
  write_text(dir / "c.ini", "[optimize]\nsolver = bfgs\n");
  r = gaitlab(dir, "--config " + (dir / "c.ini").string() + " optimize");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("[optimize] solver: unknown solver 'bfgs'"), std::string::npos) << r.err;
  // A placeholder in a value or a name is printed, not expanded (Boost 1.74
  // loops for ever formatting it).
  r = gaitlab(dir, "optimize --speed %value%");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  r = gaitlab(dir, "inverse --%canonical_option%");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
}

TEST(CliOptimize, BadOptionValuesAreUsageErrors) {
  TempDir dir;
  CommandResult r = gaitlab(dir, "optimize --intervals 7 --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "gaitlab optimize: intervals N must be even and at least 2 (Simpson's rule)\n");
  r = gaitlab(dir, "optimize --solver bfgs");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown solver 'bfgs'"), std::string::npos);
  r = gaitlab(dir, "optimize --tf-bounds 1:0.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--tf-bounds: lower bound 1 exceeds upper bound 0.5"), std::string::npos);
  r = gaitlab(dir, "optimize --speed nan");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("speed"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "summary.json"));
}

TEST(CliOptimize, PhysiologicalBoundsAreOptionsAndThePlausibilityIsReported) {
  TempDir dir;
  // One joint's limit in N m (the swing knee's 96 N m is not reached),
  // the swing foot and thigh bounded: recorded, and reported when active.
  // At 1.6 m/s, where 2 seeded starts find the contact-bounded step.
  const CommandResult r =
      gaitlab(dir,
              "optimize --starts 2 --speed 1.6 --torque-limit 1000,1000,1000,96,1000 "
              "--torque-limit-unit N_m "
              "--max-foot-height 0.45 --swing-thigh-range-deg 60:150 --out " +
                  (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const Json summary = Json::parse(read_text(dir / "out" / "summary.json"));
  const ResultRecord record = read_record(summary, "summary.json");
  const Json& problem = record.settings["problem"];
  EXPECT_EQ(problem["torque_limits"]["unit"], "N m");
  EXPECT_EQ(problem["torque_limits"]["limit_T1_T2_T3_T4_T6"][3], 96.0);
  EXPECT_EQ(problem["max_foot_height"], 0.45);
  EXPECT_NEAR(problem["swing_thigh_range_rad"][1].get<double>(), 150 * kRadPerDeg, 1e-15);
  // Solved from the optimum without the torque limits.
  EXPECT_TRUE(summary["result"]["stages"].contains("without_torque_limits"));
  const Json& human = summary["plausibility"];
  ASSERT_EQ(human["items"].size(), 16u);
  EXPECT_EQ(human["items"][0]["key"], "peak_T1_per_kg");
  EXPECT_EQ(human["items"][0]["unit"], "N m/kg");
  double highest_toe = 0;
  for (const Json& item : human["items"]) {
    if (item["key"] == "highest_swing_toe") highest_toe = item["value"].get<double>();
  }
  EXPECT_LE(highest_toe, 0.45 + 1e-3);  // the bound, within the between-node dip
  EXPECT_NE(r.out.find("plausibility"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("active limits:"), std::string::npos) << r.out;
  for (const char* bad : {"--torque-limit 1,2", "--torque-limit 0", "--torque-limit x",
                          "--torque-limit 3 --torque-limit-unit kg", "--max-foot-height -1",
                          "--swing-thigh-range-deg 150:60"}) {
    const CommandResult e = gaitlab(dir, std::string("optimize ") + bad);
    EXPECT_EQ(e.status, 2) << bad;
    EXPECT_EQ(lines(e.err), 1) << bad << ": " << e.err;
  }
}

TEST(CliSweep, WritesOneRowPerSpeed) {
  TempDir dir;
  const CommandResult r = gaitlab(
      // The default reading's nominal start alone is infeasible at some
      // speeds; 8 starts (the default) solve every speed of the sweep.
      dir, "sweep --speeds 1.0:1.8:0.4 --starts 8 --threads 2 --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const NumericTable t = read_numeric_csv(dir / "out" / "sweep.csv");
  ASSERT_EQ(t.row_count(), 3u);
  EXPECT_EQ(t.columns[0], "speed");
  EXPECT_DOUBLE_EQ(t.row(2)[0], 1.8);
  EXPECT_EQ(t.row(2)[*t.column_index("feasible")], 1.0);
  EXPECT_EQ(Json::parse(read_text(dir / "out" / "sweep.json"))["speeds"].size(), 3u);
  // Each speed's plausibility (optim/plausibility.hpp) beside its numbers.
  ASSERT_TRUE(t.column_index("highest_swing_toe").has_value());
  EXPECT_GT(t.row(2)[*t.column_index("highest_swing_toe")], 0);
  EXPECT_GE(t.row(2)[*t.column_index("outside_human")], 0);
}

TEST(CliSimulate, TorquesOfASampledMotionDriveTheModelAlongIt) {
  // sample -> inverse gives the motion's exact torques; simulate from its
  // first row follows it for a while (the open loop drifts: 0.2 s here).
  TempDir dir;
  ASSERT_EQ(
      gaitlab(dir, "sample --duration 0.2 --rate 500 --out " + (dir / "k.csv").string()).status, 0);
  ASSERT_EQ(gaitlab(dir, "inverse --in " + (dir / "k.csv").string() + " --out " +
                             (dir / "t.csv").string())
                .status,
            0);
  const CommandResult r = gaitlab(dir, "simulate --torques " + (dir / "t.csv").string() +
                                           " --interp cubic --rtol 1e-10 --atol 1e-12 --out " +
                                           (dir / "sim.csv").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const Trajectory sim = read_trajectory_csv(dir / "sim.csv");
  const Kinematics motion = read_kinematics_csv(dir / "k.csv");
  ASSERT_EQ(sim.size(), motion.size());  // at the input's time points
  // Cubic torques at 2 ms: input error ~ h^4 T'''' ~ 1e-7 relative, grown
  // ~150 times over 0.2 s: well inside 1e-3 rad.
  EXPECT_LT((sim.back().q - motion.back().q).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_TRUE(std::filesystem::exists(dir / "sim_events.csv"));
  EXPECT_EQ(read_text(dir / "sim_events.csv").substr(0, 11), "event,t,th1");
}

TEST(CliSimulate, AnIntegratorFailureIsAResultNotACrash) {
  TempDir dir;
  ASSERT_EQ(gaitlab(dir, "sample --out " + (dir / "k.csv").string()).status, 0);
  ASSERT_EQ(gaitlab(dir, "inverse --in " + (dir / "k.csv").string() + " --out " +
                             (dir / "t.csv").string())
                .status,
            0);
  const CommandResult r = gaitlab(dir, "simulate --torques " + (dir / "t.csv").string() +
                                           " --max-steps 1 --out " + (dir / "sim.csv").string());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("integrator_failure"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("CV_TOO_MUCH_WORK"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir / "sim.csv"));
}

TEST(CliSimulate, BadTorqueFilesAndOptionsAreRefused) {
  TempDir dir;
  write_text(dir / "t.csv", "t,T1,T2,T3,T4\n0,1,2,3,4\n");
  CommandResult r = gaitlab(dir, "simulate --initial rest --torques " + (dir / "t.csv").string() +
                                     " --out " + (dir / "o.csv").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("missing column 'T6'"), std::string::npos) << r.err;
  write_text(dir / "t.csv", "t,T1,T2,T3,T4,T6\n0,0,0,0,0,0\n0.1,0,0,0,0,0\n");
  r = gaitlab(dir, "simulate --initial rest --torques " + (dir / "t.csv").string() +
                       " --method rk4 --out " + (dir / "o.csv").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown method 'rk4'"), std::string::npos) << r.err;
  // A torque-only file with --initial rest: the model falls from upright.
  r = gaitlab(dir, "simulate --initial rest --torques " + (dir / "t.csv").string() + " --out " +
                       (dir / "o.csv").string());
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST(CliOptimize, ContinuationWritesBothStepsAndExplicitOptionsOverrideThePreset) {
  TempDir dir;
  // A coarse grid and one start: the files' shape is under test, not the optimum.
  const CommandResult r = gaitlab(dir,
                                  "optimize --problem periodic1 --steady-steps 3 --starts 1 "
                                  "--intervals 20 --out " +
                                      (dir / "out").string());
  ASSERT_TRUE(r.status == 0 || r.status == 3) << r.err;
  const Json summary = Json::parse(read_text(dir / "out" / "summary.json"));
  const Json problem = read_record(summary, "summary.json").settings["problem"];
  EXPECT_EQ(problem["steady_steps"], 3);       // the explicit option
  EXPECT_EQ(problem["steady_speed"], "mean");  // the preset's
  ASSERT_EQ(summary["steps"].size(), 2u);
  EXPECT_EQ(summary["steps"][1]["stance_leg"], 2);
  EXPECT_TRUE(summary.contains("steady_plan"));
  // Periodic by construction: the steady step's ends are the touchdown state
  // and its swap, to roundoff.
  EXPECT_LT(summary["periodicity_error"].get<double>(), 1e-9);
  const NumericTable table = read_numeric_csv(dir / "out" / "trajectory.csv");
  ASSERT_EQ(table.row_count(), 201u + 200u);  // the touchdown instant once
  const std::size_t step = *table.column_index("step"), x = *table.column_index("stance_x");
  EXPECT_EQ(table.row(200)[step], 0.0);
  EXPECT_EQ(table.row(201)[step], 1.0);
  EXPECT_EQ(table.row(201)[x], table.row(200)[*table.column_index("X2")]);
  // Readers take the first step of a walking plan.
  EXPECT_EQ(read_trajectory_csv(dir / "out" / "trajectory.csv").size(), 201u);
  EXPECT_EQ(gaitlab(dir, "optimize --problem nope").status, 2);
}

TEST(CliReproduce, WritesTheStudyAndItsTable) {
  TempDir dir;
  const std::string out = (dir / "repro").string();
  const CommandResult r =
      gaitlab(dir,
              "reproduce --variants 'spec hip_height_touchdown' --starts 2 --max-starts 2 "
              "--paper-era-variants spec --paper-era-evals 300 --paper-era-start-tf 0.6 --out " +
                  out);
  ASSERT_EQ(r.status, 0) << r.err;
  const TextTable rows = read_text_csv(dir / "repro" / "reproduction.csv");
  ASSERT_EQ(rows.rows.size(), 3u);
  EXPECT_EQ(rows.rows[2][rows.column("label")], "spec, NM 300 evals from tf 0.6 s");
  EXPECT_TRUE(std::filesystem::exists(dir / "repro" / "variants" / "spec" / "summary.json"));
  const Json record = Json::parse(read_text(dir / "repro" / "reproduction.json"));
  EXPECT_EQ(record["paper_tf"], 0.61);
  EXPECT_TRUE(record.contains("closest_physical_reading"));
  ASSERT_EQ(gaitlab(dir, "tables " + out + " --out " + (dir / "tables").string()).status, 0);
  EXPECT_NE(read_text(dir / "tables" / "table_reproduction.md").find("| spec |"),
            std::string::npos);
  EXPECT_EQ(gaitlab(dir, "reproduce --variants 'spec nope' --out " + out).status, 2);
  EXPECT_EQ(gaitlab(dir, "reproduce --bounds-scales 'x' --out " + out).status, 2);
}

// The shipped study's config parses (every key known) and runs; its lists
// are overridden to one quick solve.
TEST(CliReproduce, TheShippedConfigRuns) {
  TempDir dir;
  const std::string config = std::string(GAITLAB_SOURCE_DIR) + "/experiments/reproduction.ini";
  const CommandResult r =
      gaitlab(dir, "--config " + config +
                       " reproduce --variants spec --starts 2 --max-starts 2 --bounds-variants '' "
                       "--fixed-tf-variants '' --hip-bound-variants '' --paper-era-variants '' "
                       "--torque-limit-variants '' --foot-height-variants '' --out " +
                       (dir / "repro").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const Json record = Json::parse(read_text(dir / "repro" / "reproduction.json"));
  // What the file set and the command line did not override.
  EXPECT_EQ(record["record"]["settings"]["reproduction"]["torque_limit_values_N_m_per_kg"].size(),
            9u);
  EXPECT_EQ(record["record"]["settings"]["reproduction"]["min_step_fraction"], 0.25);
}

TEST(CliReplay, ReplaysAPlanAndWritesItsFiles) {
  TempDir dir;
  ASSERT_EQ(gaitlab(dir, "optimize --starts 2 --out " + (dir / "plan").string()).status, 0);
  const CommandResult r = gaitlab(dir, "replay --plan " + (dir / "plan").string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"replay.csv", "deviation.csv", "events.csv", "replay.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "plan" / "replay" / f)) << f;
  }
  const Json j = Json::parse(read_text(dir / "plan" / "replay" / "replay.json"));
  const ResultRecord record = read_record(j, "replay.json");
  EXPECT_EQ(record.command, "replay");
  const Json& integrator = record.settings["replay"]["integrator"];
  EXPECT_EQ(integrator["method"], "erk");
  EXPECT_EQ(integrator["table"], "fehlberg78");
  // The plan it replayed, by path and content.
  ASSERT_EQ(record.inputs.size(), 1u);
  EXPECT_EQ(record.inputs[0].role, "plan");
  EXPECT_EQ(record.inputs[0].sha1, input_file("plan", dir / "plan" / "summary.json").sha1);
  EXPECT_TRUE(j["deviation"]["first_exceeds_s"].contains("1_deg"));
  // Beside the deviation, its numerical floor: the exact-input replay at
  // 100x tighter tolerances lies below the one at the settings.
  const Json& floor = j["numerical_floor"];
  EXPECT_EQ(floor["factor"], 100);
  EXPECT_EQ(floor["tightened"]["rtol"], floor["at_settings"]["rtol"].get<double>() / 100);
  EXPECT_TRUE(floor.contains("this_run_vs_tightened_deg"));
  // The replay starts exactly on the plan.
  const Trajectory replayed = read_trajectory_csv(dir / "plan" / "replay" / "replay.csv");
  const Trajectory planned = read_trajectory_csv(dir / "plan" / "trajectory.csv");
  EXPECT_EQ(replayed.front().q, planned.front().q);
  EXPECT_EQ(gaitlab(dir, "replay --plan " + (dir / "nowhere").string()).status, 1);
  // Too few samples for the cubic's end-derivative estimates (2 Hz over a
  // 0.96 s step): a bad value, one line naming it, and no result directory.
  const CommandResult few =
      gaitlab(dir, "replay --plan " + (dir / "plan").string() +
                       " --input sampled --fs 2 --interp cubic --out " + (dir / "few").string());
  EXPECT_EQ(few.status, 2) << few.err;
  EXPECT_NE(few.err.find("cubic interpolation needs at least 5 samples"), std::string::npos)
      << few.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "few"));
}

TEST(CliInverse, DifferentiatesAnglesOnlyFiles) {
  // The sample motion's angles alone: Savitzky-Golay (order 3, 11 samples at
  // 100 Hz) on a smooth motion errs by its fit's truncation, ~1 % of T here.
  TempDir dir;
  ASSERT_EQ(gaitlab(dir, "sample --out " + (dir / "k.csv").string()).status, 0);
  const Kinematics k = read_kinematics_csv(dir / "k.csv");
  std::string angles = "t,th1,th2,th3,th4,th6\n";
  for (const KinematicSample& s : k) {
    angles += format_double(s.t);
    for (double v : s.q) angles += "," + format_double(v);
    angles += "\n";
  }
  write_text(dir / "angles.csv", angles);
  const CommandResult r =
      gaitlab(dir, "inverse --differentiate savgol --in " + (dir / "angles.csv").string() +
                       " --out " + (dir / "o.csv").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const Trajectory t = read_trajectory_csv(dir / "o.csv");
  const FiveLinkModel model;
  double worst = 0, peak = 0;
  for (std::size_t i = 0; i < k.size(); ++i) {
    const Vector5 exact = inverse_dynamics(model, k[i].q, k[i].qd, k[i].qdd);
    worst = std::max(worst, (t[i].torque - exact).cwiseAbs().maxCoeff());
    peak = std::max(peak, exact.cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 0.02 * peak);
  write_text(dir / "uneven.csv",
             "t,th1,th2,th3,th4,th6\n0,1,1,1,1,1\n0.1,1,1,1,1,1\n0.3,1,1,1,1,1\n0.4,1,1,1,1,1\n");
  const CommandResult bad =
      gaitlab(dir, "inverse --differentiate central --in " + (dir / "uneven.csv").string() +
                       " --out " + (dir / "o2.csv").string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("not uniformly spaced"), std::string::npos) << bad.err;
}

TEST(CliStudy, RunsShardsAndMergesThemIntoTheWholeStudy) {
  TempDir dir;
  // Any plan will do for sharding; the spec's step solves from its nominal start alone.
  ASSERT_EQ(
      gaitlab(dir, "optimize --problem spec --starts 1 --out " + (dir / "plan").string()).status,
      0);
  write_text(dir / "s.ini", "[study]\nplan = " + (dir / "plan").string() +
                                "\nlevels = 0, 0.01\ntrials = 3\nseed = 2\n"
                                "[arm.noise]\nside = direct\ntorque-noise = 1\n"
                                "[arm.spline]\nside = inverse\ndifferentiate = spline\n");
  CommandResult r =
      gaitlab(dir, "study " + (dir / "s.ini").string() + " --out " + (dir / "whole").string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (int i = 0; i < 2; ++i) {
    r = gaitlab(dir, "study " + (dir / "s.ini").string() + " --shard " + std::to_string(i) +
                         "/2 --out " + (dir / ("part" + std::to_string(i))).string());
    ASSERT_EQ(r.status, 0) << r.err;
  }
  r = gaitlab(dir, "merge " + (dir / "part1").string() + " " + (dir / "part0").string() +
                       " --out " + (dir / "merged").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_text(dir / "merged" / "summary.csv"), read_text(dir / "whole" / "summary.csv"));
  EXPECT_EQ(read_text(dir / "merged" / "trials.csv"), read_text(dir / "whole" / "trials.csv"));
  EXPECT_EQ(read_text(dir / "merged" / "deviation_curves.csv"),
            read_text(dir / "whole" / "deviation_curves.csv"));
  const Json merged = Json::parse(read_text(dir / "merged" / "study.json"));
  EXPECT_EQ(merged["run"]["complete"], true);
  const ResultRecord whole = read_record(Json::parse(read_text(dir / "whole" / "study.json")), "");
  EXPECT_EQ(whole.settings["study"]["seed"], 2);
  EXPECT_EQ(whole.seed, 2u);
  // --trials overrides the file.
  r = gaitlab(dir,
              "study " + (dir / "s.ini").string() + " --trials 1 --out " + (dir / "one").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Json::parse(read_text(dir / "one" / "study.json"))["run"]["trials"], 4);
  // --plan overrides the file's plan: the same study on the same plan, found elsewhere.
  write_text(dir / "elsewhere.ini",
             std::regex_replace(read_text(dir / "s.ini"), std::regex("plan = .*"),
                                "plan = " + (dir / "missing").string()));
  r = gaitlab(dir, "study " + (dir / "elsewhere.ini").string() + " --out " +
                       (dir / "missing_plan").string());
  EXPECT_EQ(r.status, 1);
  r = gaitlab(dir, "study " + (dir / "elsewhere.ini").string() + " --plan " +
                       (dir / "plan").string() + " --out " + (dir / "override").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_text(dir / "override" / "trials.csv"), read_text(dir / "whole" / "trials.csv"));
  // The plan is recorded by its path and its content's hash.
  const ResultRecord over =
      read_record(Json::parse(read_text(dir / "override" / "study.json")), "");
  ASSERT_EQ(over.inputs.size(), 2u);
  EXPECT_EQ(over.inputs[1].role, "plan");
  EXPECT_EQ(over.inputs[1].path, (dir / "plan" / "summary.json").string());
  EXPECT_EQ(over.inputs[1].sha1, whole.inputs[1].sha1);
}

TEST(CliStudy, BadStudyFilesAreNamed) {
  TempDir dir;
  // A bad value in a file is the file's error: exit 1, naming file, section
  // and key.
  write_text(dir / "s.ini", "[study]\nplan = x\nlevels = 0.1\n[arm.a]\nside = sideways\n");
  CommandResult r =
      gaitlab(dir, "study " + (dir / "s.ini").string() + " --out " + (dir / "o").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find((dir / "s.ini").string() + ": [arm.a] side: unknown side 'sideways'"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  write_text(dir / "s.ini", "[study]\nplan = x\nlevels = 0.1, x\n[arm.a]\nside = direct\n");
  r = gaitlab(dir, "study " + (dir / "s.ini").string() + " --out " + (dir / "o").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("[study] levels: 'x' is not a finite number"), std::string::npos) << r.err;
  write_text(dir / "s.ini",
             "[study]\nplan = x\nlevels = 0.1\n[arm.a]\nside = direct\ntorque-noise = -1\n");
  r = gaitlab(dir, "study " + (dir / "s.ini").string() + " --out " + (dir / "o").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("[arm.a] perturbation scales must be finite and not negative"),
            std::string::npos)
      << r.err;
  write_text(dir / "s.ini",
             "[study]\nplan = x\nlevels = 0.1\n[arm.a]\nside = direct\ntorque-nois = 1\n");
  r = gaitlab(dir, "study " + (dir / "s.ini").string() + " --out " + (dir / "o").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("[arm.a] torque-nois: not an option"), std::string::npos) << r.err;
  r = gaitlab(dir, "merge " + (dir / "nowhere").string() + " --out " + (dir / "o").string());
  EXPECT_EQ(r.status, 1);
}

TEST(CliReport, TablesAndFiguresFromResultDirectories) {
  TempDir dir;
  const std::string fixtures = std::string(GAITLAB_SOURCE_DIR) + "/tests/report/fixtures";
  CommandResult r = gaitlab(dir, "tables " + fixtures + "/sweep " + fixtures +
                                     "/paired --format tex --out " + (dir / "tables").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(read_text(dir / "tables" / "table_speed_sweep.tex").find("\\toprule"),
            std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "tables" / "table_paired_paired.tex"));
  r = gaitlab(dir, "tables " + fixtures + "/plan");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("| slsqp | native | converged |"), std::string::npos) << r.out;
  r = gaitlab(dir, "tables " + dir.path().string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  r = gaitlab(dir, "plot " + fixtures + "/plan --out " + (dir / "figures").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "figures" / "step_plan_fig3_stick.gp"));
}

}  // namespace
}  // namespace gaitlab
