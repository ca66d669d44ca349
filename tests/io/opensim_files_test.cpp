#include "io/opensim_files.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <numbers>
#include <random>

#include "io/opensim_table.hpp"
#include "model/joint_angles.hpp"
#include "model/units.hpp"
#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

using test::error_of;
using test::read_text;
using test::TempDir;
using test::write_text;

constexpr double kEps = std::numeric_limits<double>::epsilon();

// OpenSim's classic Storage header (the inverse-dynamics tool's), tab separated.
const char* kClassicSto =
    "Inverse Dynamics Generalized Forces\n"
    "version=1\n"
    "nRows=2\n"
    "nColumns=3\n"
    "inDegrees=no\n"
    "\n"
    "Units are S.I. units (second, meters, Newtons, ...)\n"
    "If the header above contains a line with 'inDegrees', this indicates whether rotational "
    "values are in degrees (yes) or radians (no).\n"
    "\n"
    "endheader\n"
    "time\ta_moment\tb_moment\n"
    "0\t1.5\t-2\n"
    "0.01\t1.25\t-2.5\n";

TEST(OpenSimTable, RoundTripsEveryDoubleBitForBit) {
  TempDir dir;
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<std::uint64_t> bits;
  OpenSimTable table;
  table.name = "random";
  table.data.columns = {"time", "x", "y"};
  for (int i = 0; i < 300; ++i) {
    std::vector<double> row{i * 0.01};
    while (row.size() < 3) {
      const std::uint64_t b = bits(rng);
      double v;
      std::memcpy(&v, &b, sizeof v);
      if (std::isfinite(v)) row.push_back(v);
    }
    table.data.add_row(row);
  }
  write_opensim_table(dir / "r.sto", table);
  const OpenSimTable back = read_opensim_table(dir / "r.sto");
  EXPECT_EQ(back.name, "random");
  EXPECT_FALSE(back.in_degrees);
  ASSERT_EQ(back.data.columns, table.data.columns);
  ASSERT_EQ(back.data.row_count(), table.data.row_count());
  for (std::size_t i = 0; i < table.data.row_count(); ++i) {
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_EQ(std::memcmp(&back.data.row(i)[c], &table.data.row(i)[c], sizeof(double)), 0);
    }
  }
}

TEST(OpenSimTable, ReadsTheHeaderVariantsOpenSimWrites) {
  TempDir dir;
  // Classic (version 1, a name line, free text, tabs).
  write_text(dir / "a.sto", kClassicSto);
  const OpenSimTable a = read_opensim_table(dir / "a.sto");
  EXPECT_EQ(a.name, "Inverse Dynamics Generalized Forces");
  EXPECT_FALSE(a.in_degrees);
  ASSERT_EQ(a.data.row_count(), 2u);
  EXPECT_EQ(a.data.row(1)[2], -2.5);

  // OpenSim 4's STOFileAdapter: no name, version=3, DataType, OpenSimVersion,
  // no nRows or nColumns; spaces between cells; CRLF; degrees.
  write_text(dir / "b.mot",
             "DataRate=100.000000\r\nDataType=double\r\nversion=3\r\nOpenSimVersion=4.1\r\n"
             "inDegrees=yes\r\nendheader\r\ntime   q1 q2\r\n0   10   20\r\n0.01 11 21\r\n");
  const OpenSimTable b = read_opensim_table(dir / "b.mot");
  EXPECT_EQ(b.name, "");
  EXPECT_TRUE(b.in_degrees);
  EXPECT_EQ(b.data.columns, (std::vector<std::string>{"time", "q1", "q2"}));
  EXPECT_EQ(b.data.row(1)[2], 21);

  // Without inDegrees OpenSim reads radians; "Yes" in any case is degrees;
  // a byte-order mark is skipped.
  write_text(dir / "c.mot", "\xEF\xBB\xBFmotion\nendheader\ntime\tq\n0\t1\n");
  EXPECT_FALSE(read_opensim_table(dir / "c.mot").in_degrees);
  EXPECT_EQ(read_opensim_table(dir / "c.mot").name, "motion");
  write_text(dir / "d.mot", "inDegrees=Yes\nendheader\ntime\tq\n0\t1\n");
  EXPECT_TRUE(read_opensim_table(dir / "d.mot").in_degrees);
}

TEST(OpenSimTable, RefusesMalformedFilesNamingFileAndLine) {
  TempDir dir;
  const auto error = [&](const std::string& text) {
    write_text(dir / "bad.sto", text);
    return error_of([&] { read_opensim_table(dir / "bad.sto"); });
  };
  const std::string file = (dir / "bad.sto").string();
  EXPECT_EQ(error("time\tq\n0\t1\n"), file + ": no 'endheader' line (not an OpenSim .mot or .sto)");
  EXPECT_EQ(error("inDegrees=maybe\nendheader\ntime\tq\n0\t1\n"),
            file + ":1: inDegrees is 'maybe', not yes or no");
  EXPECT_EQ(error("nRows=3\nendheader\ntime\tq\n0\t1\n"),
            file + ": the header says nRows=3, the file has 1 rows");
  EXPECT_EQ(error("nColumns=3\nendheader\ntime\tq\n0\t1\n"),
            file + ": the header says nColumns=3, the file has 2 columns");
  EXPECT_EQ(error("nRows=-1\nendheader\ntime\tq\n0\t1\n"),
            file + ":1: nRows: '-1' is not a whole number");
  EXPECT_EQ(error("endheader\nt\tq\n0\t1\n"), file + ":2: the first column is 't', not time");
  EXPECT_EQ(error("endheader\ntime\tq\tq\n0\t1\t2\n"), file + ":2: column 'q' appears twice");
  EXPECT_EQ(error("endheader\ntime\tq\n0\t1\t2\n"), file + ":3: 3 cells, the header has 2 columns");
  EXPECT_EQ(error("endheader\ntime\tq\n0\tnan\n"),
            file + ":3: column q: 'nan' is not a finite number");
  EXPECT_EQ(error("endheader\ntime\tq\n0\t1e999\n"),
            file + ":3: column q: '1e999' is not a finite number");
  EXPECT_EQ(error("endheader\ntime\tq\n"), file + ": no data rows");
  EXPECT_EQ(error("endheader\n"), file + ":1: no column names after 'endheader'");
}

Kinematics swinging_motion() {
  Kinematics k;
  for (int i = 0; i <= 50; ++i) {
    const double t = i * 0.01;
    KinematicSample s{t, Vector5::Zero(), Vector5::Zero(), Vector5::Zero()};
    for (Eigen::Index j = 0; j < 5; ++j) {
      s.q[j] = std::numbers::pi / 2 + 0.4 * std::sin(2 * t + j) * (j % 2 ? 1 : -1);
    }
    k.push_back(s);
  }
  return k;
}

TEST(OpenSimMotion, RoundTripsAbsoluteAnglesThroughJointAnglesInDegrees) {
  // Degrees out and radians back cost at most a rounding of each of the two
  // scalings (2 eps relative on a joint angle below pi) on top of the ten
  // sums of the angle map: within 16 eps * 4 pi.
  TempDir dir;
  const Kinematics k = swinging_motion();
  write_opensim_motion(dir / "m.mot", k);
  const OpenSimTable table = read_opensim_table(dir / "m.mot");
  EXPECT_TRUE(table.in_degrees);
  std::vector<std::string> expected{"time"};
  for (const std::string& n : opensim_coordinate_names()) expected.push_back(n);
  EXPECT_EQ(table.data.columns, expected);
  const AngleTable back = read_opensim_angles(dir / "m.mot");
  ASSERT_EQ(back.t.size(), k.size());
  for (std::size_t i = 0; i < k.size(); ++i) {
    EXPECT_EQ(back.t[i], k[i].t);
    EXPECT_LE((back.q[i] - k[i].q).cwiseAbs().maxCoeff(), 16 * kEps * 4 * std::numbers::pi);
  }
  // The file's numbers are the joint angles in degrees.
  EXPECT_DOUBLE_EQ(table.data.row(7)[1 + kSwingKnee],
                   (k[7].q[kLink4] - k[7].q[kLink3]) * kDegPerRad);
}

TEST(OpenSimMotion, ReadsRadiansWhenTheHeaderSaysSo) {
  TempDir dir;
  std::string text = "endheader\ntime";
  for (const std::string& n : opensim_coordinate_names()) text += "\t" + n;
  text += "\textra\n0\t0.1\t0.2\t0.3\t0.4\t0.5\t9\n";
  write_text(dir / "r.sto", text);
  const AngleTable a = read_opensim_angles(dir / "r.sto");
  EXPECT_EQ(a.q[0], absolute_angles(Vector5{0.1, 0.2, 0.3, 0.4, 0.5}));
}

TEST(OpenSimMoments, RoundTripBitForBitInTorqueOrder) {
  TempDir dir;
  Trajectory trajectory;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0, 100);
  for (int i = 0; i < 40; ++i) {
    TrajectorySample s{{i * 0.005, Vector5::Zero(), Vector5::Zero(), Vector5::Zero()},
                       Vector5::Zero()};
    for (Eigen::Index j = 0; j < 5; ++j) s.torque[j] = n(rng);
    trajectory.push_back(s);
  }
  write_opensim_moments(dir / "id.sto", trajectory);
  const OpenSimTable table = read_opensim_table(dir / "id.sto");
  EXPECT_EQ(table.data.columns[1 + kStanceHip], "hip_angle_stance_moment");
  EXPECT_EQ(table.data.row(3)[1 + kStanceHip], trajectory[3].torque[kLink6]);  // T6
  const TorqueTable back = read_opensim_moments(dir / "id.sto");
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    EXPECT_EQ(back.t[i], trajectory[i].t);
    EXPECT_EQ(back.torque[i], trajectory[i].torque);
  }
}

TEST(OpenSimMoments, NameTheMissingColumnAndABackwardTime) {
  TempDir dir;
  write_text(dir / "a.sto", kClassicSto);
  EXPECT_EQ(error_of([&] { read_opensim_moments(dir / "a.sto"); }),
            (dir / "a.sto").string() + ": no column 'ankle_angle_stance_moment'");
  std::string text = "endheader\ntime";
  for (const std::string& n : opensim_coordinate_names()) text += "\t" + n;
  text += "\n0\t0\t0\t0\t0\t0\n0\t0\t0\t0\t0\t0\n";
  write_text(dir / "b.mot", text);
  EXPECT_EQ(error_of([&] { read_opensim_angles(dir / "b.mot"); }),
            (dir / "b.mot").string() + ":4: time 0 does not increase");
}

TEST(OpenSimModel, HoldsTheModelsParametersExactly) {
  ModelParameters p;
  p.M6 = 51.25;
  p.I3 = 0.1 + 0.02;  // a value whose shortest form has 17 digits
  p.g = 9.80665;
  const std::string xml = opensim_model_xml(p);
  EXPECT_NE(xml.find("<gravity>0 -9.80665 0</gravity>"), std::string::npos);
  EXPECT_NE(xml.find("<Body name=\"hat\">\n\t\t\t\t\t<mass>51.25</mass>\n\t\t\t\t\t<mass_center>0 "
                     "0.325 0</mass_center>"),
            std::string::npos);
  EXPECT_NE(xml.find("<inertia>0.12000000000000001 0.12000000000000001 0.12000000000000001 0 0 "
                     "0</inertia>"),
            std::string::npos);
  // The swing thigh hangs from the hip: its COM and knee at negative y.
  EXPECT_NE(xml.find("<mass_center>0 -0.173 0</mass_center>"), std::string::npos);
  EXPECT_NE(xml.find("<translation>0 -0.4 0</translation>"), std::string::npos);
  EXPECT_NE(xml.find("<coordinate>knee_angle_swing</coordinate>"), std::string::npos);
  EXPECT_EQ(xml.find("nan"), std::string::npos);
}

TEST(InputFormat, FollowsTheExtensionUnlessTold) {
  EXPECT_EQ(input_format_of("a.mot", "auto"), InputFormat::opensim);
  EXPECT_EQ(input_format_of("a.sto", "auto"), InputFormat::opensim);
  EXPECT_EQ(input_format_of("a.csv", "auto"), InputFormat::csv);
  EXPECT_EQ(input_format_of("a.txt", "opensim"), InputFormat::opensim);
  EXPECT_EQ(input_format_of("a.mot", "csv"), InputFormat::csv);
  EXPECT_EQ(error_of([] { input_format_of("a.mot", "xml"); }),
            "unknown format 'xml' (auto, csv, opensim)");
}

}  // namespace
}  // namespace gaitlab
