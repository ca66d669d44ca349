// The result of `gaitlab reproduce`: DIR/reproduction.csv (one row per run:
// group, reading, settings, tf, J, peak torques, the paper's claims,
// physicality), DIR/reproduction.json (the record, the verdicts: the readings
// nearest the paper's tf) and DIR/variants/NAME/, each reading's optimum as
// `gaitlab optimize` writes it.
#pragma once

#include <filesystem>
#include <vector>

#include "experiments/reproduction.hpp"
#include "io/result_record.hpp"

namespace gaitlab {

Json reproduction_settings_json(const ReproductionSettings& settings);

void write_reproduction_result(const std::filesystem::path& out, ResultRecord record,
                               const FiveLinkModel& model, const ReproductionSettings& settings,
                               const std::vector<ReproductionRow>& rows, double seconds);

}  // namespace gaitlab
