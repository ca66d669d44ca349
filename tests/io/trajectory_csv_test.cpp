#include "io/trajectory_csv.hpp"

#include <gtest/gtest.h>

#include "io/numeric_csv.hpp"
#include "model/five_link_model.hpp"
#include "support/compare.hpp"
#include "support/temp_dir.hpp"
#include "trajectory/sample_motion.hpp"

namespace gaitlab {
namespace {

using test::error_of;
using test::read_text;
using test::TempDir;
using test::write_text;

constexpr const char* kSpecHeader =
    "t,th1,th2,th3,th4,th6,thd1,thd2,thd3,thd4,thd6,thdd1,thdd2,thdd3,thdd4,thdd6,T1,T2,T3,T4,T6";

TEST(TrajectoryCsv, HeaderIsExactlyTheSpecSchema) {
  TempDir dir;
  const Trajectory traj = with_inverse_dynamics_torques(FiveLinkModel(), sample_motion({}));
  write_trajectory_csv(dir / "t.csv", traj, {{"X1", std::vector<double>(traj.size(), 0.5)}});
  const std::string text = read_text(dir / "t.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')), std::string(kSpecHeader) + ",X1");
}

TEST(TrajectoryCsv, FullTrajectoryRoundTripsExactly) {
  TempDir dir;
  const Trajectory traj = with_inverse_dynamics_torques(FiveLinkModel(), sample_motion({}));
  write_trajectory_csv(dir / "t.csv", traj);
  const Trajectory back = read_trajectory_csv(dir / "t.csv");
  ASSERT_EQ(back.size(), traj.size());
  for (std::size_t i = 0; i < traj.size(); ++i) {
    EXPECT_EQ(back[i].t, traj[i].t);
    EXPECT_EQ(back[i].q, traj[i].q);
    EXPECT_EQ(back[i].qd, traj[i].qd);
    EXPECT_EQ(back[i].qdd, traj[i].qdd);
    EXPECT_EQ(back[i].torque, traj[i].torque);
  }
}

TEST(TrajectoryCsv, KinematicsAreReadByNameInAnyColumnOrder) {
  TempDir dir;
  // Shuffled columns plus an unknown one: reading is by header name.
  std::string header = "note";
  std::string row = "7";
  const std::vector<std::string> names = kinematics_column_names();
  for (auto it = names.rbegin(); it != names.rend(); ++it) {
    header += "," + *it;
    row += "," + std::to_string(names.size() - (it - names.rbegin()));
  }
  write_text(dir / "k.csv", header + "\n" + row + "\n");
  const Kinematics k = read_kinematics_csv(dir / "k.csv");
  ASSERT_EQ(k.size(), 1u);
  EXPECT_EQ(k[0].t, 1.0);  // column 1 of the schema
  EXPECT_EQ(k[0].q(kLink6), 6.0);
  EXPECT_EQ(k[0].qdd(kLink6), 16.0);
}

TEST(TrajectoryCsv, MissingColumnIsNamed) {
  TempDir dir;
  write_text(dir / "k.csv", "t,th1,th2\n0,1,2\n");
  EXPECT_EQ(error_of([&] { read_kinematics_csv(dir / "k.csv"); }),
            (dir / "k.csv").string() + ":1: missing column 'th3'");
  write_kinematics_csv(dir / "kin.csv", sample_motion({}));
  EXPECT_EQ(error_of([&] { read_trajectory_csv(dir / "kin.csv"); }),
            (dir / "kin.csv").string() + ":1: missing column 'T1'");
}

TEST(TrajectoryCsv, TimeMustIncrease) {
  TempDir dir;
  const Kinematics k = sample_motion({});
  write_kinematics_csv(dir / "k.csv", k);
  std::string text = read_text(dir / "k.csv");
  // Repeat the third data row (file line 4) as line 5.
  std::vector<std::string> lines;
  for (std::size_t start = 0, end; (end = text.find('\n', start)) != std::string::npos;
       start = end + 1) {
    lines.push_back(text.substr(start, end - start));
  }
  lines.insert(lines.begin() + 4, lines[3]);
  std::string edited;
  for (const std::string& l : lines) edited += l + "\n";
  write_text(dir / "k.csv", edited);
  EXPECT_EQ(error_of([&] { read_kinematics_csv(dir / "k.csv"); }),
            (dir / "k.csv").string() + ":5: t = 0.02 does not increase (previous row: t = 0.02)");
}

TEST(TrajectoryCsv, HeaderOnlyIsRefused) {
  TempDir dir;
  write_text(dir / "k.csv", std::string(kSpecHeader) + "\n");
  EXPECT_EQ(error_of([&] { read_kinematics_csv(dir / "k.csv"); }),
            (dir / "k.csv").string() + ": no data rows");
}

}  // namespace
}  // namespace gaitlab
