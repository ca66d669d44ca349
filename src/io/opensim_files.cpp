#include "io/opensim_files.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.hpp"
#include "io/file_error.hpp"
#include "io/opensim_table.hpp"
#include "model/joint_angles.hpp"
#include "model/units.hpp"
#include "util/format_double.hpp"

namespace gaitlab {
namespace {

// One body of the chain, in its own frame: y along the link's angle
// direction, the origin at the joint it shares with its parent.
struct OsimBody {
  const char* name;
  double mass, com_y, inertia;
};

// One pin joint: parent frame (a body, or ground) with the joint's location in it.
struct OsimJoint {
  const char* name;
  const char* parent;  // "ground" or a body name
  const char* child;
  double location_y;  // in the parent's frame
};

std::string xyz(double x, double y, double z) {
  return format_double(x) + " " + format_double(y) + " " + format_double(z);
}

std::string parent_path(const char* name) {
  return std::string(name) == "ground" ? "/ground" : "/bodyset/" + std::string(name);
}

// A column by name, each value within +-bound (in the file's unit; the
// lab's CSV readers' ranges, io/trajectory_csv.cpp, docs/reliability.md).
std::vector<double> column(const OpenSimTable& table, const std::string& name,
                           const std::filesystem::path& path, double bound, const char* unit) {
  const auto index = table.data.column_index(name);
  if (!index) throw FileError(path.string() + ": no column '" + name + "'");
  std::vector<double> values;
  values.reserve(table.data.row_count());
  for (std::size_t r = 0; r < table.data.row_count(); ++r) {
    const double v = table.data.row(r)[*index];
    if (!(std::abs(v) <= bound)) {
      throw FileError(path.string() + ":" + std::to_string(table.data.line_numbers[r]) +
                      ": column '" + name + "' = " + format_double(v) + " lies outside +-" +
                      format_double(bound) + " " + unit + " (docs/reliability.md, \"Limits\")");
    }
    values.push_back(v);
  }
  return values;
}

std::vector<double> increasing_times(const OpenSimTable& table, const std::filesystem::path& path) {
  std::vector<double> t = column(table, "time", path, 1e6, "s");
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!(t[i] > t[i - 1])) {
      throw FileError(path.string() + ":" + std::to_string(table.data.line_numbers[i]) + ": time " +
                      format_double(t[i]) + " does not increase");
    }
  }
  return t;
}

}  // namespace

const std::array<std::string, 5>& opensim_coordinate_names() {
  static const std::array<std::string, 5> names = {"ankle_angle_stance", "knee_angle_stance",
                                                   "hip_angle_stance", "hip_angle_swing",
                                                   "knee_angle_swing"};
  return names;
}

std::string opensim_moment_name(Eigen::Index chain_joint) {
  return opensim_coordinate_names().at(static_cast<std::size_t>(chain_joint)) + "_moment";
}

std::string opensim_model_xml(const ModelParameters& p) {
  // Bodies and joints in chain order; the swing leg's frames point from its
  // distal joint up, so its points sit at negative y (model/joint_angles.hpp).
  const OsimBody bodies[5] = {{"shank_stance", p.M1, p.D1, p.I1},
                              {"thigh_stance", p.M2, p.D2, p.I2},
                              {"hat", p.M6, p.D6, p.I6},
                              {"thigh_swing", p.M3, -p.D3, p.I3},
                              {"shank_swing", p.M4, -p.D4, p.I4}};
  const OsimJoint joints[5] = {{"ankle_stance", "ground", "shank_stance", 0.0},
                               {"knee_stance", "shank_stance", "thigh_stance", p.L1},
                               {"hip_stance", "thigh_stance", "hat", p.L2},
                               {"hip_swing", "hat", "thigh_swing", 0.0},
                               {"knee_swing", "thigh_swing", "shank_swing", -p.L3}};
  const char* torque_names[5] = {"T1", "T2", "T6", "T3", "T4"};  // chain order
  const std::string range =
      format_double(-std::numbers::pi) + " " + format_double(std::numbers::pi);

  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
    << "<OpenSimDocument Version=\"40000\">\n"
    << "\t<Model name=\"gaitlab_five_link\">\n"
    << "\t\t<credits>gaitlab: the planar five-link walker of Yen and Nagurka; absolute angles "
       "th = 90 deg + the sum of the joint angles from the ground out (docs/opensim.md)</credits>\n"
    << "\t\t<length_units>meters</length_units>\n"
    << "\t\t<force_units>N</force_units>\n"
    << "\t\t<gravity>" << xyz(0, -p.g, 0) << "</gravity>\n"
    << "\t\t<Ground name=\"ground\" />\n"
    << "\t\t<BodySet name=\"bodyset\">\n\t\t\t<objects>\n";
  for (const OsimBody& b : bodies) {
    // Only Izz acts in the plane; Ixx = Iyy = Izz keeps the tensor physical.
    x << "\t\t\t\t<Body name=\"" << b.name << "\">\n"
      << "\t\t\t\t\t<mass>" << format_double(b.mass) << "</mass>\n"
      << "\t\t\t\t\t<mass_center>" << xyz(0, b.com_y, 0) << "</mass_center>\n"
      << "\t\t\t\t\t<inertia>" << xyz(b.inertia, b.inertia, b.inertia) << " 0 0 0</inertia>\n"
      << "\t\t\t\t</Body>\n";
  }
  x << "\t\t\t</objects>\n\t\t</BodySet>\n"
    << "\t\t<JointSet name=\"jointset\">\n\t\t\t<objects>\n";
  for (std::size_t j = 0; j < 5; ++j) {
    const OsimJoint& jt = joints[j];
    const std::string parent_frame = std::string(jt.parent) + "_offset";
    const std::string child_frame = std::string(jt.child) + "_offset";
    x << "\t\t\t\t<PinJoint name=\"" << jt.name << "\">\n"
      << "\t\t\t\t\t<socket_parent_frame>" << parent_frame << "</socket_parent_frame>\n"
      << "\t\t\t\t\t<socket_child_frame>" << child_frame << "</socket_child_frame>\n"
      << "\t\t\t\t\t<coordinates>\n"
      << "\t\t\t\t\t\t<Coordinate name=\"" << opensim_coordinate_names()[j] << "\">\n"
      << "\t\t\t\t\t\t\t<default_value>0</default_value>\n"
      << "\t\t\t\t\t\t\t<default_speed_value>0</default_speed_value>\n"
      << "\t\t\t\t\t\t\t<range>" << range << "</range>\n"
      << "\t\t\t\t\t\t\t<clamped>false</clamped>\n"
      << "\t\t\t\t\t\t\t<locked>false</locked>\n"
      << "\t\t\t\t\t\t</Coordinate>\n"
      << "\t\t\t\t\t</coordinates>\n"
      << "\t\t\t\t\t<frames>\n"
      << "\t\t\t\t\t\t<PhysicalOffsetFrame name=\"" << parent_frame << "\">\n"
      << "\t\t\t\t\t\t\t<socket_parent>" << parent_path(jt.parent) << "</socket_parent>\n"
      << "\t\t\t\t\t\t\t<translation>" << xyz(0, jt.location_y, 0) << "</translation>\n"
      << "\t\t\t\t\t\t\t<orientation>0 0 0</orientation>\n"
      << "\t\t\t\t\t\t</PhysicalOffsetFrame>\n"
      << "\t\t\t\t\t\t<PhysicalOffsetFrame name=\"" << child_frame << "\">\n"
      << "\t\t\t\t\t\t\t<socket_parent>" << parent_path(jt.child) << "</socket_parent>\n"
      << "\t\t\t\t\t\t\t<translation>0 0 0</translation>\n"
      << "\t\t\t\t\t\t\t<orientation>0 0 0</orientation>\n"
      << "\t\t\t\t\t\t</PhysicalOffsetFrame>\n"
      << "\t\t\t\t\t</frames>\n"
      << "\t\t\t\t</PinJoint>\n";
  }
  x << "\t\t\t</objects>\n\t\t</JointSet>\n"
    << "\t\t<ForceSet name=\"forceset\">\n\t\t\t<objects>\n";
  for (std::size_t j = 0; j < 5; ++j) {
    // optimal_force 1: the control is the joint torque in N m.
    x << "\t\t\t\t<CoordinateActuator name=\"" << torque_names[j] << "\">\n"
      << "\t\t\t\t\t<coordinate>" << opensim_coordinate_names()[j] << "</coordinate>\n"
      << "\t\t\t\t\t<optimal_force>1</optimal_force>\n"
      << "\t\t\t\t\t<min_control>-Inf</min_control>\n"
      << "\t\t\t\t\t<max_control>Inf</max_control>\n"
      << "\t\t\t\t</CoordinateActuator>\n";
  }
  x << "\t\t\t</objects>\n\t\t</ForceSet>\n"
    << "\t\t<MarkerSet name=\"markerset\">\n\t\t\t<objects>\n";
  const struct {
    const char* name;
    const char* body;
    double x, y;
  } markers[3] = {{"hip", "hat", 0, 0},
                  {"ankle_swing", "shank_swing", 0, -p.L4},
                  {"toe_swing", "shank_swing", p.L5, -p.L4}};
  for (const auto& m : markers) {
    x << "\t\t\t\t<Marker name=\"" << m.name << "\">\n"
      << "\t\t\t\t\t<socket_parent_frame>/bodyset/" << m.body << "</socket_parent_frame>\n"
      << "\t\t\t\t\t<location>" << xyz(m.x, m.y, 0) << "</location>\n"
      << "\t\t\t\t</Marker>\n";
  }
  x << "\t\t\t</objects>\n\t\t</MarkerSet>\n"
    << "\t</Model>\n"
    << "</OpenSimDocument>\n";
  return x.str();
}

void write_opensim_model(const std::filesystem::path& path, const ModelParameters& parameters) {
  const std::string xml = opensim_model_xml(parameters);
  write_file_atomically(path, [&](std::ostream& out) { out << xml; });
}

void write_opensim_motion(const std::filesystem::path& path, const Kinematics& kinematics) {
  OpenSimTable table;
  table.name = "gaitlab motion (joint angles, docs/opensim.md)";
  table.in_degrees = true;
  table.data.columns = {"time"};
  for (const std::string& n : opensim_coordinate_names()) table.data.columns.push_back(n);
  for (const KinematicSample& s : kinematics) {
    const Vector5 phi = joint_angles(s.q);
    table.data.add_row({s.t, phi[0] * kDegPerRad, phi[1] * kDegPerRad, phi[2] * kDegPerRad,
                        phi[3] * kDegPerRad, phi[4] * kDegPerRad});
  }
  write_opensim_table(path, table);
}

void write_opensim_moments(const std::filesystem::path& path, const Trajectory& trajectory) {
  OpenSimTable table;
  table.name = "Inverse Dynamics Generalized Forces";
  table.in_degrees = false;
  table.data.columns = {"time"};
  for (Eigen::Index j = 0; j < 5; ++j) table.data.columns.push_back(opensim_moment_name(j));
  for (const TrajectorySample& s : trajectory) {
    const Vector5 c = chain_torques(s.torque);
    table.data.add_row({s.t, c[0], c[1], c[2], c[3], c[4]});
  }
  write_opensim_table(path, table);
}

void write_opensim_external_loads(const std::filesystem::path& xml,
                                  const std::filesystem::path& mot, const FiveLinkModel& model,
                                  const Trajectory& trajectory) {
  const GaitColumns gait = gait_columns(model, trajectory);
  OpenSimTable table;
  table.name = "gaitlab ground reaction (stance foot, docs/opensim.md)";
  table.in_degrees = false;
  table.data.columns = {"time"};
  for (const char* kind : {"ground_force_v", "ground_force_p", "ground_torque_"}) {
    for (const char* axis : {"x", "y", "z"}) table.data.columns.push_back(kind + std::string(axis));
  }
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    table.data.add_row({trajectory[i].t, gait.ground_force_x[i], gait.ground_force_y[i], 0.0,
                        gait.centre_of_pressure[i], 0.0, 0.0, 0.0, 0.0, 0.0});
  }
  write_opensim_table(mot, table);
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n"
    << "<OpenSimDocument Version=\"40000\">\n"
    << "\t<ExternalLoads name=\"gaitlab_ground_reaction\">\n"
    << "\t\t<objects>\n"
    << "\t\t\t<ExternalForce name=\"stance_foot\">\n"
    << "\t\t\t\t<applied_to_body>shank_stance</applied_to_body>\n"
    << "\t\t\t\t<force_expressed_in_body>ground</force_expressed_in_body>\n"
    << "\t\t\t\t<point_expressed_in_body>ground</point_expressed_in_body>\n"
    << "\t\t\t\t<force_identifier>ground_force_v</force_identifier>\n"
    << "\t\t\t\t<point_identifier>ground_force_p</point_identifier>\n"
    << "\t\t\t\t<torque_identifier>ground_torque_</torque_identifier>\n"
    << "\t\t\t\t<data_source_name>Unassigned</data_source_name>\n"
    << "\t\t\t</ExternalForce>\n"
    << "\t\t</objects>\n"
    << "\t\t<groups />\n"
    << "\t\t<datafile>" << mot.filename().string() << "</datafile>\n"
    << "\t</ExternalLoads>\n"
    << "</OpenSimDocument>\n";
  const std::string text = x.str();
  write_file_atomically(xml, [&](std::ostream& out) { out << text; });
}

AngleTable read_opensim_angles(const std::filesystem::path& path) {
  const OpenSimTable table = read_opensim_table(path);
  AngleTable angles;
  angles.t = increasing_times(table, path);
  std::array<std::vector<double>, 5> joint;
  const double scale = table.in_degrees ? kRadPerDeg : 1.0;
  for (Eigen::Index j = 0; j < 5; ++j) {
    joint[j] = column(table, opensim_coordinate_names()[j], path, 1e3 / scale,
                      table.in_degrees ? "deg" : "rad");
  }
  angles.q.reserve(angles.t.size());
  for (std::size_t i = 0; i < angles.t.size(); ++i) {
    Vector5 phi;
    for (Eigen::Index j = 0; j < 5; ++j) phi[j] = joint[j][i] * scale;
    angles.q.push_back(absolute_angles(phi));
  }
  return angles;
}

TorqueTable read_opensim_moments(const std::filesystem::path& path) {
  const OpenSimTable table = read_opensim_table(path);
  TorqueTable torques;
  torques.t = increasing_times(table, path);
  std::array<std::vector<double>, 5> chain;
  for (Eigen::Index j = 0; j < 5; ++j) {
    chain[j] = column(table, opensim_moment_name(j), path, 1e7, "N m");
  }
  torques.torque.reserve(torques.t.size());
  for (std::size_t i = 0; i < torques.t.size(); ++i) {
    Vector5 c;
    for (Eigen::Index j = 0; j < 5; ++j) c[j] = chain[j][i];
    torques.torque.push_back(torques_from_chain(c));
  }
  return torques;
}

InputFormat input_format_of(const std::filesystem::path& path, const std::string& format) {
  if (format == "csv") return InputFormat::csv;
  if (format == "opensim") return InputFormat::opensim;
  if (format != "auto") {
    throw std::invalid_argument("unknown format '" + format + "' (auto, csv, opensim)");
  }
  const std::string ext = path.extension().string();
  return ext == ".mot" || ext == ".sto" ? InputFormat::opensim : InputFormat::csv;
}

}  // namespace gaitlab
