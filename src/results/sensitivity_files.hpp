// The result of `gaitlab sensitivity` (docs/sensitivity.md): OUT/
// singular_values.csv (t, sigma1..sigma10 of Phi(t, 0) with angles in deg
// and rates in deg/s, ftle_per_s), parameters.csv (each parameter's effect
// per 1 %, ranked at the end, then at each event), prediction.csv (with a
// study: each direct arm's predicted deviation band per level) and
// sensitivity.json (the record, the amplification, the most amplified
// direction, the leading parameters, the predictions, the timings).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/linear_prediction.hpp"
#include "experiments/sensitivity_report.hpp"
#include "io/result_record.hpp"

namespace gaitlab {

void write_sensitivity_result(const std::filesystem::path& out, ResultRecord record,
                              const SensitivityReport& report, const ReplaySettings& replay,
                              const LinearSettings& linear,
                              const std::vector<ArmPrediction>& predictions);

// arm,level,t,median_deg,p05_deg,p95_deg: one row per arm, level and time.
void write_prediction_csv(const std::filesystem::path& path,
                          const std::vector<ArmPrediction>& predictions);

}  // namespace gaitlab
