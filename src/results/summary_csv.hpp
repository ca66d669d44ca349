// A study's summary.csv: one row per arm, level and metric
// (experiments/study_summary.hpp), with the linear prediction's rows when
// the study has linear = on.
#pragma once

#include <filesystem>
#include <vector>

#include "experiments/study_summary.hpp"
#include "results/trials_csv.hpp"

namespace gaitlab {

StudyTable summary_table(const std::vector<SummaryRow>& rows);
void write_summary_csv(const std::filesystem::path& path, const std::vector<SummaryRow>& rows);

}  // namespace gaitlab
