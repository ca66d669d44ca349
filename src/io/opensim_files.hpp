// The five-link model and its motions in OpenSim's files (docs/opensim.md):
// the model as an OpenSim 4 .osim (five bodies, pin joints along the chain,
// a coordinate actuator per joint torque), the angles as a .mot of the
// chain's joint angles (model/joint_angles.hpp) in degrees, the torques as an
// inverse-dynamics .sto (`<coordinate>_moment`, N m), and readers that bring
// an OpenSim motion or torque file back to the spec's absolute angles and T
// order. No OpenSim library is used: the files follow its documented formats.
#pragma once

#include <array>
#include <filesystem>
#include <string>

#include "io/trajectory_csv.hpp"
#include "model/five_link_model.hpp"
#include "model/parameters.hpp"
#include "trajectory/trajectory.hpp"

namespace gaitlab {

// The OpenSim name of each chain joint's coordinate, in chain order
// (kStanceAnkle ... kSwingKnee): ankle_angle_stance, knee_angle_stance,
// hip_angle_stance, hip_angle_swing, knee_angle_swing.
const std::array<std::string, 5>& opensim_coordinate_names();
// "<coordinate>_moment", the column OpenSim's inverse dynamics writes.
std::string opensim_moment_name(Eigen::Index chain_joint);

// The .osim text of `parameters` (every number in shortest round-trip form).
std::string opensim_model_xml(const ModelParameters& parameters);
void write_opensim_model(const std::filesystem::path& path, const ModelParameters& parameters);

// time and the five joint angles in degrees (inDegrees=yes).
void write_opensim_motion(const std::filesystem::path& path, const Kinematics& kinematics);
// time and the five `<coordinate>_moment` columns, N m (inDegrees=no).
void write_opensim_moments(const std::filesystem::path& path, const Trajectory& trajectory);

// The stance foot's ground reaction (model/ground_reaction.hpp) as an
// OpenSim external load: `mot` holds time, ground_force_v{x,y,z} (N),
// ground_force_p{x,y,z} (the centre of pressure, m, in ground) and
// ground_torque_{x,y,z} (zero: in the plane the centre of pressure carries
// the whole moment); `xml` an ExternalLoads with one ExternalForce on the
// stance shank (the exported model's stance foot is the ground side of its
// ankle joint), force and point expressed in ground, its datafile the .mot
// by file name (docs/opensim.md, "External loads").
void write_opensim_external_loads(const std::filesystem::path& xml,
                                  const std::filesystem::path& mot, const FiveLinkModel& model,
                                  const Trajectory& trajectory);

// The five coordinate columns by name (others ignored; degrees or radians
// as the header says), as absolute angles q in rad. Throws FileError naming
// the file and a missing column, or times that do not increase.
AngleTable read_opensim_angles(const std::filesystem::path& path);
// The five `<coordinate>_moment` columns by name, in T order (T1 .. T6).
TorqueTable read_opensim_moments(const std::filesystem::path& path);

// How a command reads a table: `format` is "csv", "opensim", or "auto" (by
// the extension: .mot and .sto are OpenSim's, anything else the lab's CSV).
enum class InputFormat { csv, opensim };
InputFormat input_format_of(const std::filesystem::path& path, const std::string& format);

}  // namespace gaitlab
