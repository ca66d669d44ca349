// The lab's exchange format (spec: "Trajectory file"): reading kinematics or
// full trajectories by column name and writing the schema's columns in order,
// followed by any extra columns.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "model/five_link_model.hpp"
#include "trajectory/trajectory.hpp"

namespace gaitlab {

class ContentHash;

// The schema's column names, in the schema's order.
const std::vector<std::string>& kinematics_column_names();  // t, th*, thd*, thdd*
const std::vector<std::string>& trajectory_column_names();  // the above, then T1..T6

// Reads the columns t, th*, thd*, thdd* by header name (others are ignored).
// Of a walking plan (a file with a `step` column, e.g. the periodic
// continuation's) every reader takes the rows of step 0, the first step.
// Throws std::runtime_error "FILE:LINE: ..." for a missing column, a cell that
// is not a finite number, times that do not increase, or no data rows.
// threads parse the file (0: every core); the result does not depend on them.
Kinematics read_kinematics_csv(const std::filesystem::path& path, unsigned threads = 1);
// The same, plus the torque columns T1, T2, T3, T4, T6.
Trajectory read_trajectory_csv(const std::filesystem::path& path, unsigned threads = 1);

// Only the columns t and th1, th2, th3, th4, th6 (measured angles), by name.
struct AngleTable {
  std::vector<double> t;
  std::vector<Vector5> q;
};
AngleTable read_angles_csv(const std::filesystem::path& path, unsigned threads = 1);

// Only the columns t and T1, T2, T3, T4, T6 (a torque history), by name.
struct TorqueTable {
  std::vector<double> t;
  std::vector<Vector5> torque;
};
TorqueTable read_torque_csv(const std::filesystem::path& path);

// An optional column that follows the schema's own (X1, Y1, ...).
struct ExtraColumn {
  std::string name;
  std::vector<double> values;  // one per sample
};

// The gait columns every trajectory file of the lab carries after the
// schema's own: X1, X2, Y1 (spec, "The paper's displacements"), Ytoe, the
// swing toe's height, and the stance foot's reaction Fx0, Fy0 (N) and CoP0
// (m forward of the stance ankle; docs/spec-extensions.md). The one place
// they are assembled.
std::vector<ExtraColumn> gait_extra_columns(const FiveLinkModel& model,
                                            const Trajectory& trajectory, unsigned threads = 1);

// Writes atomically, at full precision. Throws if an extra column's length
// differs from the number of samples or its name clashes with the schema.
// threads format the rows (0: every core); the bytes do not depend on them.
void write_kinematics_csv(const std::filesystem::path& path, const Kinematics& kinematics,
                          unsigned threads = 1);
void write_trajectory_csv(const std::filesystem::path& path, const Trajectory& trajectory,
                          const std::vector<ExtraColumn>& extras = {}, unsigned threads = 1,
                          ContentHash* hash = nullptr);

}  // namespace gaitlab
