// A study's directory: trials.csv (one row per trial), deviation_curves.csv,
// summary.csv (one row per arm, level and metric) and study.json (the record
// with the study as resolved, the scales, the measured record, the floors,
// the run). trials.csv holds every number at full precision, so that merging
// shards (`gaitlab merge`) recomputes a bit-identical summary.
#pragma once

#include <filesystem>
#include <vector>

#include "experiments/study_file.hpp"
#include "experiments/study_runner.hpp"
#include "io/json_file.hpp"
#include "io/plan_file.hpp"
#include "io/result_record.hpp"
#include "io/text_csv.hpp"

namespace gaitlab {

// trials.csv and summary.csv as tables of their cells' exact text, with each
// column's kind (the writers below, and the Python module's typed arrays).
enum class ColumnKind { text, integer, number };  // number: "" is a missing value
struct StudyTable {
  TextTable table;
  std::vector<ColumnKind> kinds;  // one per column
};
StudyTable trials_table(const std::vector<TrialRecord>& records);
StudyTable summary_table(const std::vector<SummaryRow>& rows);

void write_trials_csv(const std::filesystem::path& path, const std::vector<TrialRecord>& records);
// Throws FileError naming the file, the row and the column: a cell that is
// not a finite number, an index (level_index, trial) that is not a whole
// number 0 .. 2^31 - 1, an unknown side or joint.
std::vector<TrialRecord> read_trials_csv(const std::filesystem::path& path);

// deviation_curves.csv, arm,level_index,trial,d0..d(P-1): each direct
// trial's deviation curve (deg) at the replay's P output times, empty after
// the run ended (written with trials.csv by run_study and the merge, whose
// row parser this reader shares). Fills the deviation_curve of the matching
// records (same arm, level, trial).
void read_deviation_curves_csv(const std::filesystem::path& path,
                               std::vector<TrialRecord>& records);

void write_summary_csv(const std::filesystem::path& path, const std::vector<SummaryRow>& rows);

// What the instruments alone do in this study, for study.json's "floors":
// "integration", the exact-input replay of the plan at the study's settings
// and at 100x tighter tolerances (when the study has a direct arm); and
// "unperturbed", each arm at level 0 (the direct side's input with no
// perturbation, the inverse side's estimate from noise-free samples).
Json study_floors_json(const StudyContext& context);
// One trial's floor (StudyContext::trial_floor) for a result file: trial 0,
// its rtol and atol, both runs' steps and floor_deg.
Json trial_floor_json(const StudyContext::TrialFloor& floor);

// The study definition as JSON (the record's settings; `gaitlab merge`
// compares the parts' for equality).
Json study_json(const StudyDefinition& study);

// The plan a study runs on: its directory's, or the optimizer's default
// problem solved at the source's speed first and written to OUT/plan as
// `gaitlab optimize` writes it (with `record`, command "study (plan)").
// Throws std::runtime_error if that solve is infeasible.
PlanFile study_plan(const PlanSource& source, const std::filesystem::path& out,
                    ResultRecord record);

// The directory of a study (or one shard of it): the files above, from
// records in memory in the study's order (run_trials).
void write_study_result(const std::filesystem::path& out, ResultRecord record,
                        const StudyContext& context, const std::vector<TrialRecord>& records,
                        const RunSettings& run, double seconds);

// Runs the study (stream_trials) and writes the same directory as its trials
// finish: trials.csv and deviation_curves.csv row by row, the summary from
// one arm and level's metric values at a time (experiments/study_summary.hpp),
// so that memory does not grow with the number of trials. The files are
// byte for byte those of run_trials and write_study_result (but for the
// run's wall time in study.json).
struct StudyRunResult {
  std::size_t trials = 0;
  double seconds = 0;  // running and writing the trials
};
StudyRunResult run_study(const std::filesystem::path& out, ResultRecord record,
                         const StudyContext& context, const RunSettings& run);

// The shards of one study (the same study and the same plan by content)
// merged into `out`, in the study's order, streaming: each part's files are
// read row by row in a k-way merge (two open files per part, one trial of
// each held), so 1,000 shards merge in the memory of one. Checked: every
// part's study.json, its shard (0 .. N-1 each once; a missing one is a
// FileError too, unless allow_incomplete) and a first trial before anything
// is written; then every trial as it is merged, one of the study's and of
// the part's shard and after the part's row before it (FileError naming
// the file, row and column). `out` is the result directory's temporary: a
// failed merge leaves nothing at the final path.
struct MergeSummary {
  std::size_t trials = 0;
  std::size_t expected = 0;         // arms x levels x trials
  std::vector<int> missing_shards;  // only with allow_incomplete
};
MergeSummary merge_study_parts(const std::vector<std::filesystem::path>& parts,
                               const std::filesystem::path& out, ResultRecord record,
                               bool allow_incomplete = false);

}  // namespace gaitlab
