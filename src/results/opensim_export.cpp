#include "results/opensim_export.hpp"

#include "io/json_file.hpp"
#include "io/opensim_files.hpp"
#include "model/joint_angles.hpp"

namespace gaitlab {

void write_opensim_export(const std::filesystem::path& out, ResultRecord record,
                          const FiveLinkModel& model, const Trajectory& trajectory) {
  write_opensim_model(out / "model.osim", model.parameters());
  write_opensim_motion(out / "motion.mot", Kinematics(trajectory.begin(), trajectory.end()));
  write_opensim_moments(out / "inverse_dynamics.sto", trajectory);
  write_opensim_external_loads(out / "external_loads.xml", out / "external_loads.mot", model,
                               trajectory);
  Json coordinates = Json::array();
  const char* absolute[5] = {"th1 - 90 deg", "th2 - th1", "th6 - th2", "th3 - th6", "th4 - th3"};
  const char* torque[5] = {"T1", "T2", "T6", "T3", "T4"};
  for (Eigen::Index j = 0; j < 5; ++j) {
    coordinates.push_back({{"coordinate", opensim_coordinate_names()[j]},
                           {"angle", absolute[j]},
                           {"moment", opensim_moment_name(j)},
                           {"torque", torque[j]}});
  }
  write_json_file(out / "export.json", {{"record", record_json(record)},
                                        {"samples", trajectory.size()},
                                        {"duration_s", trajectory.back().t - trajectory.front().t},
                                        {"coordinates", coordinates}});
}

}  // namespace gaitlab
