// The result of `gaitlab sweep`: DIR/sweep.csv, one row per speed (tf, step
// length, J, peak torques, feasibility, work), and DIR/sweep.json, the record
// and every speed's full solve.
#pragma once

#include <filesystem>
#include <vector>

#include "io/result_record.hpp"
#include "optim/speed_sweep.hpp"

namespace gaitlab {

void write_sweep_result(const std::filesystem::path& out, ResultRecord record,
                        const std::vector<FirstStepProblem>& problems,
                        const SpeedSweepResult& result, const SpeedSweepSettings& settings,
                        double seconds);

}  // namespace gaitlab
