// gaitlab sensitivity, and a study with linear = on, end to end.
#include <gtest/gtest.h>

#include "io/json_file.hpp"
#include "io/numeric_csv.hpp"
#include "io/text_csv.hpp"
#include "support/gaitlab_command.hpp"

namespace gaitlab {
namespace {

using test::CommandResult;
using test::gaitlab;
using test::lines;
using test::read_text;
using test::TempDir;
using test::write_text;

std::string plan_dir(const TempDir& dir) {
  const std::string out = (dir / "plan").string();
  const CommandResult r = gaitlab(dir, "optimize --out " + out);
  EXPECT_EQ(r.status, 0) << r.err;
  return out;
}

std::string small_study(const TempDir& dir, const std::string& plan) {
  const std::string file = (dir / "small.ini").string();
  write_text(file,
             "[study]\nplan = " + plan +
                 "\nlevels = 0, 0.001\ntrials = 6\nseed = 3\nfs = 100\ninput = sampled\n"
                 "interp = cubic\nlinear = on\n\n[arm.white]\nside = direct\n"
                 "torque-noise = 1\n\n[arm.spline]\nside = inverse\ndifferentiate = spline\n");
  return file;
}

TEST(CliSensitivity, WritesTheAmplificationParametersAndPredictions) {
  TempDir dir;
  const std::string plan = plan_dir(dir);
  const std::string study = small_study(dir, plan);
  const std::string out = (dir / "sens").string();
  CommandResult r =
      gaitlab(dir, "sensitivity --plan " + plan + " --study " + study + " --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const NumericTable sv = read_numeric_csv(dir / "sens" / "singular_values.csv");
  EXPECT_EQ(sv.columns.size(), 12u);
  EXPECT_EQ(sv.row(0)[1], 1.0);  // Phi(0, 0) = I
  for (const auto& row : sv.rows()) {
    for (int k = 1; k < 10; ++k) EXPECT_GE(row[k], row[k + 1]);  // sorted singular values
  }
  const TextTable p = read_text_csv(dir / "sens" / "parameters.csv");
  EXPECT_EQ(p.rows.front()[p.column("rank")], "1");
  // Each row says what its 1 % is of: a model parameter, a bias's RMS
  // torque, a gain's torque at each instant.
  const auto unit_of = [&](const std::string& name) {
    for (const auto& row : p.rows) {
      if (row[p.column("parameter")] == name) return row[p.column("unit")];
    }
    return std::string("(absent)");
  };
  EXPECT_EQ(unit_of("M1"), "1 % of the parameter");
  EXPECT_EQ(unit_of("bias_T2"), "1 % of the joint's RMS torque");
  EXPECT_EQ(unit_of("gain_T2"), "1 % of the joint's torque");
  const Json j = Json::parse(read_text(dir / "sens" / "sensitivity.json"));
  EXPECT_GT(j["amplification"]["sigma1_at_end"].get<double>(), 1.0);
  EXPECT_EQ(j["predictions"].size(), 1u);  // the direct arm only
  EXPECT_EQ(j["predictions"][0]["levels"].size(), 2u);
  EXPECT_TRUE(std::filesystem::exists(dir / "sens" / "prediction.csv"));
  // Tables and figures read the directory.
  r = gaitlab(dir, "tables " + out + " --format csv --out " + (dir / "t").string());
  EXPECT_EQ(r.status, 0) << r.err;

  // ERK cannot integrate sensitivities: one line, exit 2.
  r = gaitlab(dir, "sensitivity --plan " + plan + " --linear-method erk --out " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--linear-method must be adams or bdf"), std::string::npos) << r.err;
}

TEST(CliSensitivity, AStudyWithLinearOnMergesToTheSameSummary) {
  // The prediction depends on the study and plan alone, so the shards' rows
  // and linear.csv are the whole study's and merge keeps them byte for byte.
  TempDir dir;
  const std::string plan = plan_dir(dir);
  const std::string study = small_study(dir, plan);
  ASSERT_EQ(gaitlab(dir, "study " + study + " --out " + (dir / "whole").string()).status, 0);
  ASSERT_EQ(gaitlab(dir, "study " + study + " --shard 0/2 --out " + (dir / "p0").string()).status,
            0);
  ASSERT_EQ(gaitlab(dir, "study " + study + " --shard 1/2 --out " + (dir / "p1").string()).status,
            0);
  const CommandResult m =
      gaitlab(dir, "merge " + (dir / "p0").string() + " " + (dir / "p1").string() + " --out " +
                       (dir / "m").string());
  ASSERT_EQ(m.status, 0) << m.err;
  EXPECT_EQ(read_text(dir / "m" / "summary.csv"), read_text(dir / "whole" / "summary.csv"));
  EXPECT_EQ(read_text(dir / "m" / "linear.csv"), read_text(dir / "whole" / "linear.csv"));
  const std::string summary = read_text(dir / "whole" / "summary.csv");
  EXPECT_NE(summary.find("white,direct,0.001,linear_exceeds_1deg,2000,"), std::string::npos);
  EXPECT_NE(summary.find("white,direct,0.001,deviation_deg_at_25pct_tf,6,"), std::string::npos);
  EXPECT_EQ(summary.find("spline,inverse,0.001,linear_"), std::string::npos);

  // A bad value of the key is named with the file and section.
  write_text(dir / "bad.ini",
             read_text(study).replace(read_text(study).find("linear = on"), 11, "linear = maybe"));
  const CommandResult bad =
      gaitlab(dir, "study " + (dir / "bad.ini").string() + " --out " + (dir / "bad").string());
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("[study] linear must be on or off"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace gaitlab
