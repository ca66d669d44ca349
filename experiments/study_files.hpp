// A study's files: trials.csv (one row per trial), summary.csv (one row per
// arm, level and metric) and study.json (the study as resolved, the run's
// settings, versions and wall time). trials.csv holds every number at full
// precision, so that `gaitlab merge` recomputes a bit-identical summary.
#pragma once

#include <filesystem>
#include <vector>

#include "experiments/study_runner.hpp"
#include "io/json_file.hpp"

namespace gaitlab {

void write_trials_csv(const std::filesystem::path& path, const std::vector<TrialRecord>& records);
// Throws std::runtime_error naming the file, the row and the column.
std::vector<TrialRecord> read_trials_csv(const std::filesystem::path& path);

// arm,level_index,trial,d0..d(P-1): each direct trial's deviation curve (deg)
// at the replay's P output times, empty after the run ended.
void write_deviation_curves_csv(const std::filesystem::path& path,
                                const std::vector<TrialRecord>& records, int points);
// Fills the deviation_curve of the matching records (same arm, level, trial).
void read_deviation_curves_csv(const std::filesystem::path& path,
                               std::vector<TrialRecord>& records);

void write_summary_csv(const std::filesystem::path& path, const std::vector<SummaryRow>& rows);

// What the instruments alone do in this study, for study.json's "floors":
// "integration", the exact-input replay of the plan at the study's settings
// and at 100x tighter tolerances (when the study has a direct arm); and
// "unperturbed", each arm at level 0 (the direct side's input with no
// perturbation, the inverse side's estimate from noise-free samples).
Json study_floors_json(const StudyContext& context);

// The study definition as JSON, and back (for `gaitlab merge`, which checks
// that every part ran the same study).
Json study_json(const StudyDefinition& study);

}  // namespace gaitlab
