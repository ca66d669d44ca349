// The result of `gaitlab inverse`: OUT.csv, the trajectory with the torques
// of inverse dynamics (the schema, then X1, X2, Y1, Ytoe), and OUT.json, its
// record.
#pragma once

#include <filesystem>

#include "io/json_file.hpp"
#include "io/result_record.hpp"
#include "model/five_link_model.hpp"
#include "signal/differentiation.hpp"
#include "trajectory/trajectory.hpp"

namespace gaitlab {

// {"differentiate", "cutoff_hz", "savgol_window", "savgol_order",
//  "end_extension", "end_fit", and for the spline "spline_order",
//  "spline_criterion" (and "spline_lambda" when fixed)}
Json differentiation_settings_json(Differentiation method, const DifferentiationSettings& s);

// The trajectory at `out` and its record at `record_file` (either may be a
// temporary of a ResultFiles set; `out_name` is the trajectory's final
// name, which the record lists with its hash). threads compute the gait
// columns and format the rows (0: every core); the bytes do not depend on
// them.
void write_inverse_result(const std::filesystem::path& out,
                          const std::filesystem::path& record_file,
                          const std::filesystem::path& out_name, ResultRecord record,
                          const FiveLinkModel& model, const Trajectory& trajectory, Json settings,
                          unsigned threads);

}  // namespace gaitlab
