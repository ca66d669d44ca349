// The result of `gaitlab export-opensim`: a motion and its model in
// OpenSim's files (io/opensim_files.hpp), written as one set:
// OUT/model.osim, OUT/motion.mot (joint angles, deg), OUT/inverse_dynamics.sto
// (joint moments, N m) and OUT/export.json (the record and the angle map).
#pragma once

#include <filesystem>

#include "io/result_record.hpp"
#include "model/five_link_model.hpp"
#include "trajectory/trajectory.hpp"

namespace gaitlab {

void write_opensim_export(const std::filesystem::path& out, ResultRecord record,
                          const FiveLinkModel& model, const Trajectory& trajectory);

}  // namespace gaitlab
