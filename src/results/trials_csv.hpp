// A study's trial files: trials.csv (one row per trial, every number at
// full precision, so that merging shards recomputes a bit-identical
// summary) and deviation_curves.csv (arm, level_index, trial, d0..d(P-1):
// each direct trial's deviation, deg, at the replay's P output times, empty
// after the run ended).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "experiments/study_run.hpp"
#include "experiments/trial.hpp"
#include "io/text_csv.hpp"

namespace gaitlab {

// trials.csv and summary.csv as tables of their cells' exact text, with each
// column's kind (the writers, and the Python module's typed arrays).
enum class ColumnKind { text, integer, number };  // number: "" is a missing value
struct StudyTable {
  TextTable table;
  std::vector<ColumnKind> kinds;  // one per column
};
StudyTable trials_table(const std::vector<TrialRecord>& records);

// trials.csv's header: closed-loop arms add two columns after the message
// (open-loop studies keep the columns they always had).
std::vector<std::string> trial_columns(bool feedback = false);

void write_trials_csv(const std::filesystem::path& path, const std::vector<TrialRecord>& records);
// Throws FileError naming the file, the row and the column: a cell that is
// not a finite number, an index (level_index, trial) that is not a whole
// number 0 .. 2^31 - 1, an unknown side or joint.
std::vector<TrialRecord> read_trials_csv(const std::filesystem::path& path);

// Fills the deviation_curve of the records matching a row of
// deviation_curves.csv (same arm, level, trial).
void read_deviation_curves_csv(const std::filesystem::path& path,
                               std::vector<TrialRecord>& records);

// Both files written row by row as `produce` hands records to its sink, in
// the study's order (with the closed-loop columns when `feedback`, P =
// `points` curve values), renamed into place when produce returns and
// removed if it throws. Returns the records written.
std::size_t write_trial_files(const std::filesystem::path& out, bool feedback, int points,
                              const std::function<void(const StudyRecordSink&)>& produce);

// Row by row, as the merge reads its parts' files. Whether trials.csv's
// columns are those with the closed-loop ones (else FileError); data row
// `number` (1-based) of trials.csv under those columns.
bool trial_file_feedback(const std::vector<std::string>& columns,
                         const std::filesystem::path& path);
TrialRecord trial_from_row(const std::vector<std::string>& row,
                           const std::vector<std::string>& columns,
                           const std::filesystem::path& path, std::size_t number);

// deviation_curves.csv's header (arm, level_index, trial, d0, ...), else
// FileError; data row `number` (1-based): whose trial, and its values up to
// the first empty cell (where the run ended).
void check_curve_columns(const std::vector<std::string>& columns,
                         const std::filesystem::path& path);
struct CurveRow {
  std::string arm;
  int level_index = 0, trial = 0;
  std::vector<double> values;
};
CurveRow curve_from_row(const std::vector<std::string>& row,
                        const std::vector<std::string>& columns, const std::filesystem::path& path,
                        std::size_t number);

}  // namespace gaitlab
