// gaitlab export-opensim, and inverse and simulate reading OpenSim's files.
#include <gtest/gtest.h>

#include "io/json_file.hpp"
#include "io/opensim_files.hpp"
#include "io/opensim_table.hpp"
#include "io/trajectory_csv.hpp"
#include "support/gaitlab_command.hpp"

namespace gaitlab {
namespace {

using test::CommandResult;
using test::gaitlab;
using test::lines;
using test::read_text;
using test::TempDir;

// A plan without solving: optimize stopped after a few evaluations writes a
// plan file all the same (infeasible, exit 3), which is all these tests need.
std::string rough_plan_dir(const TempDir& dir) {
  const std::string out = (dir / "plan").string();
  const CommandResult r = gaitlab(dir, "optimize --starts 1 --max-evals 5 --out " + out);
  EXPECT_TRUE(r.status == 0 || r.status == 3) << r.err;
  return out;
}

TEST(CliExportOpenSim, WritesTheModelMotionAndMomentsOfAPlan) {
  TempDir dir;
  const std::string plan = rough_plan_dir(dir);
  const std::string out = (dir / "osim").string();
  const CommandResult r =
      gaitlab(dir, "export-opensim --plan " + plan + " --samples 101 --out " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"model.osim", "motion.mot", "inverse_dynamics.sto", "export.json"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "osim" / f)) << f;
  }
  EXPECT_EQ(read_opensim_table(dir / "osim" / "motion.mot").data.row_count(), 101u);
  const Json e = Json::parse(read_text(dir / "osim" / "export.json"));
  EXPECT_EQ(e["record"]["command"], "export-opensim");
  EXPECT_EQ(e["coordinates"][2]["torque"], "T6");

  // The ground reaction as OpenSim external loads: what OpenSim's inverse
  // dynamics applies to the stance shank at the centre of pressure. Its
  // moment about the ankle, px Fy - py Fx, is the ankle moment of the
  // exported inverse dynamics (x_p Fy = T1): with the loads applied, the
  // ankle joint carries nothing (T1 up to ~300 N m: 1e-12 relative is 3e-10).
  const std::string xml = read_text(dir / "osim" / "external_loads.xml");
  EXPECT_NE(xml.find("<applied_to_body>shank_stance</applied_to_body>"), std::string::npos);
  EXPECT_NE(xml.find("<datafile>external_loads.mot</datafile>"), std::string::npos);
  const OpenSimTable loads = read_opensim_table(dir / "osim" / "external_loads.mot");
  const OpenSimTable moments = read_opensim_table(dir / "osim" / "inverse_dynamics.sto");
  ASSERT_EQ(loads.data.row_count(), 101u);
  const auto at = [](const OpenSimTable& t, const std::string& name) {
    return *t.data.column_index(name);
  };
  for (std::size_t i = 0; i < loads.data.row_count(); ++i) {
    const auto row = loads.data.row(i);
    const double moment = row[at(loads, "ground_force_px")] * row[at(loads, "ground_force_vy")] -
                          row[at(loads, "ground_force_py")] * row[at(loads, "ground_force_vx")];
    const double ankle = moments.data.row(i)[at(moments, "ankle_angle_stance_moment")];
    EXPECT_NEAR(moment, ankle, 1e-9) << "row " << i;
    EXPECT_GT(row[at(loads, "ground_force_vy")], 0) << "row " << i;
  }

  // Exactly one source.
  CommandResult both = gaitlab(
      dir, "export-opensim --plan " + plan + " --trajectory x.csv --out " + (dir / "o2").string());
  EXPECT_EQ(both.status, 2);
  EXPECT_EQ(lines(both.err), 1) << both.err;
}

TEST(CliExportOpenSim, SimulateDrivenByTheStoEqualsTheSameTorquesFromCsv) {
  // The .sto's moments are the plan's torques bit for bit, so the direct
  // dynamics they drive is the same run, file for file.
  TempDir dir;
  const std::string plan = rough_plan_dir(dir);
  ASSERT_EQ(
      gaitlab(dir, "export-opensim --plan " + plan + " --out " + (dir / "osim").string()).status,
      0);
  const std::string common = " --initial rest --interp cubic --rtol 1e-6 --atol 1e-8 --out ";
  CommandResult a =
      gaitlab(dir, "simulate --torques " + (dir / "osim/inverse_dynamics.sto").string() + common +
                       (dir / "a.csv").string());
  ASSERT_EQ(a.status, 0) << a.err;
  CommandResult b = gaitlab(
      dir, "simulate --torques " + plan + "/trajectory.csv" + common + (dir / "b.csv").string());
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(read_text(dir / "a.csv"), read_text(dir / "b.csv"));
  EXPECT_EQ(read_text(dir / "a_events.csv"), read_text(dir / "b_events.csv"));

  // An OpenSim moment file has no state to start from.
  CommandResult c =
      gaitlab(dir, "simulate --torques " + (dir / "osim/inverse_dynamics.sto").string() +
                       " --out " + (dir / "c.csv").string());
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("use --initial rest"), std::string::npos) << c.err;
}

TEST(CliExportOpenSim, InverseReadsTheMotionWithDifferentiation) {
  TempDir dir;
  const std::string plan = rough_plan_dir(dir);
  ASSERT_EQ(
      gaitlab(dir, "export-opensim --plan " + plan + " --out " + (dir / "osim").string()).status,
      0);
  const std::string mot = (dir / "osim/motion.mot").string();
  CommandResult r = gaitlab(dir, "inverse --in " + mot + " --out " + (dir / "t.csv").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("an OpenSim motion holds angles only"), std::string::npos) << r.err;
  r = gaitlab(dir,
              "inverse --in " + mot + " --differentiate spline --out " + (dir / "t.csv").string());
  ASSERT_EQ(r.status, 0) << r.err;
  // The angles come back as the plan's absolute angles (to the rounding of
  // the degree scaling, docs/opensim.md), then smoothed: the file has the
  // schema and the motion's 201 samples.
  const Trajectory t = read_trajectory_csv(dir / "t.csv");
  EXPECT_EQ(t.size(), 201u);
  // Forcing CSV on a .mot file reads it as CSV, which fails naming the file.
  r = gaitlab(dir, "inverse --format csv --in " + mot + " --differentiate spline --out " +
                       (dir / "u.csv").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(mot), std::string::npos) << r.err;
}

}  // namespace
}  // namespace gaitlab
