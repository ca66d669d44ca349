// The result of `gaitlab sweep`: DIR/sweep.csv, one row per speed (tf, step
// length, J, peak torques, feasibility, work), and DIR/sweep.json, the record
// and every speed's full solve.
#pragma once

#include <filesystem>
#include <vector>

#include "experiments/first_step_analysis.hpp"
#include "io/result_record.hpp"
#include "optim/speed_sweep.hpp"

namespace gaitlab {

void write_sweep_result(const std::filesystem::path& out, ResultRecord record,
                        const std::vector<FirstStepProblem>& problems,
                        const SpeedSweepResult& result,
                        const std::vector<FirstStepAnalysis>& analyses,
                        const SpeedSweepSettings& settings, double seconds);

}  // namespace gaitlab
