#include "results/trials_csv.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <tuple>

#include "io/atomic_file.hpp"
#include "io/file_error.hpp"
#include "results/study_cells.hpp"
#include "util/format_double.hpp"

namespace gaitlab {
namespace {

// Closed-loop arms add two columns after the message (open-loop studies
// keep the columns they always had).
constexpr const char* kFeedbackColumns[] = {"feedback_torque_share", "torque_limit_share"};

}  // namespace

std::vector<std::string> trial_columns(bool feedback) {
  std::vector<std::string> c{"arm",
                             "side",
                             "level_index",
                             "level",
                             "trial",
                             "status",
                             "end_t",
                             "max_deviation_deg",
                             "final_deviation_deg",
                             "t_exceeds_1deg",
                             "t_exceeds_5deg",
                             "t_exceeds_10deg"};
  c.insert(c.end(), {"first_violation", "t_first_violation"});
  for (EventKind k : kViolationKinds) c.push_back("t_" + event_name(k));
  c.push_back("t_" + event_name(EventKind::early_touchdown));
  c.push_back("steps");
  for (const char* what : {"rms_error_", "peak_error_", "interior_rms_error_"}) {
    for (int n : kLinkNumber) c.push_back(what + std::string("T") + std::to_string(n) + "_Nm");
  }
  for (int n : kLinkNumber) c.push_back("own_relative_rms_error_T" + std::to_string(n));
  c.insert(c.end(), {"relative_rms_error", "relative_peak_error", "interior_relative_rms_error",
                     "worst_joint", "worst_joint_relative_rms_error", "message"});
  if (feedback) c.insert(c.end(), std::begin(kFeedbackColumns), std::end(kFeedbackColumns));
  return c;
}

namespace {

ColumnKind trial_column_kind(const std::string& column) {
  if (column == "level_index" || column == "trial") return ColumnKind::integer;
  for (const char* text : {"arm", "side", "status", "first_violation", "worst_joint", "message"}) {
    if (column == text) return ColumnKind::text;
  }
  return ColumnKind::number;
}

std::vector<std::string> trial_row(const TrialRecord& r, bool feedback) {
  std::vector<std::string> row{r.arm,
                               study_side_name(r.side),
                               std::to_string(r.level_index),
                               format_double(r.level),
                               std::to_string(r.trial),
                               r.status,
                               cell(r.end_time),
                               cell(r.max_deviation),
                               cell(r.final_deviation)};
  for (const auto& e : r.exceeds) row.push_back(cell(e));
  const std::optional<std::size_t> first = r.first_violation_kind();
  row.push_back(first ? event_name(kViolationKinds[*first]) : "");
  row.push_back(cell(r.first_violation()));
  for (const auto& v : r.violation_times) row.push_back(cell(v));
  row.push_back(cell(r.early_touchdown));
  row.push_back(cell(r.steps));
  for (const auto& e : r.rms_error) row.push_back(cell(e));
  for (const auto& e : r.peak_error) row.push_back(cell(e));
  for (const auto& e : r.interior_rms_error) row.push_back(cell(e));
  for (const auto& e : r.own_relative_rms_error) row.push_back(cell(e));
  row.insert(row.end(), {cell(r.relative_rms_error), cell(r.relative_peak_error),
                         cell(r.interior_relative_rms_error),
                         r.worst_joint ? "T" + std::to_string(kLinkNumber[*r.worst_joint]) : "",
                         cell(r.worst_joint_relative_rms_error), r.message});
  if (feedback) row.insert(row.end(), {cell(r.feedback_share), cell(r.torque_limit_share)});
  return row;
}

// trials.csv has the closed-loop columns when any of its trials ran a loop.
bool any_feedback(const std::vector<TrialRecord>& records) {
  return std::any_of(records.begin(), records.end(),
                     [](const TrialRecord& r) { return r.feedback_share.has_value(); });
}

}  // namespace

StudyTable trials_table(const std::vector<TrialRecord>& records) {
  const bool feedback = any_feedback(records);
  StudyTable out{{trial_columns(feedback), {}}, {}};
  for (const std::string& c : out.table.columns) out.kinds.push_back(trial_column_kind(c));
  for (const TrialRecord& r : records) out.table.rows.push_back(trial_row(r, feedback));
  return out;
}

void write_trials_csv(const std::filesystem::path& path, const std::vector<TrialRecord>& records) {
  write_text_csv(path, trials_table(records).table);
}

// trials.csv's columns: with or without the closed-loop ones; else FileError.
bool trial_file_feedback(const std::vector<std::string>& columns,
                         const std::filesystem::path& path) {
  const bool feedback = columns == trial_columns(true);
  if (columns != trial_columns(feedback)) {
    throw FileError(path.string() + ":1: not a gaitlab trials.csv (columns differ)");
  }
  return feedback;
}

// Data row `number` (1-based) of trials.csv, whose cells are `row` under
// `columns` (trial_columns(feedback)).
TrialRecord trial_from_row(const std::vector<std::string>& row,
                           const std::vector<std::string>& columns,
                           const std::filesystem::path& path, std::size_t number) {
  const bool feedback = columns.back() == std::end(kFeedbackColumns)[-1];
  std::size_t c = 0;
  const auto where = [&](std::size_t column) { return cell_place(path, number, columns[column]); };
  const auto number_cell = [&]() -> std::optional<double> {
    const std::size_t at = c++;
    return cell_number(row[at], [&] { return where(at); });
  };
  const auto required = [&]() {
    const std::optional<double> v = number_cell();
    if (!v) throw FileError(where(c - 1) + ": empty");
    return *v;
  };
  const auto index = [&]() {
    const std::size_t at = c++;
    return cell_index(row[at], [&] { return where(at); });
  };
  TrialRecord x;
  x.arm = row[c++];
  try {
    x.side = parse_study_side(row[c++]);
  } catch (const std::invalid_argument& e) {
    throw FileError(where(c - 1) + ": " + one_line(e.what()));
  }
  x.level_index = index();
  x.level = required();
  x.trial = index();
  x.status = row[c++];
  x.end_time = number_cell();
  x.max_deviation = number_cell();
  x.final_deviation = number_cell();
  for (auto& e : x.exceeds) e = number_cell();
  c += 2;  // first_violation and its time follow from the per-event times
  for (auto& v : x.violation_times) v = number_cell();
  x.early_touchdown = number_cell();
  x.steps = number_cell();
  for (auto& e : x.rms_error) e = number_cell();
  for (auto& e : x.peak_error) e = number_cell();
  for (auto& e : x.interior_rms_error) e = number_cell();
  for (auto& e : x.own_relative_rms_error) e = number_cell();
  x.relative_rms_error = number_cell();
  x.relative_peak_error = number_cell();
  x.interior_relative_rms_error = number_cell();
  if (const std::string& joint = row[c++]; !joint.empty()) {
    for (std::size_t j = 0; j < 5; ++j) {
      if (joint == "T" + std::to_string(kLinkNumber[j])) x.worst_joint = static_cast<int>(j);
    }
    if (!x.worst_joint)
      throw FileError(where(c - 1) + ": '" + one_line(joint) + "' is not a joint");
  }
  x.worst_joint_relative_rms_error = number_cell();
  x.message = row[c++];
  if (feedback) {
    x.feedback_share = number_cell();
    x.torque_limit_share = number_cell();
  }
  return x;
}

std::vector<TrialRecord> read_trials_csv(const std::filesystem::path& path) {
  CsvReader reader(path);
  trial_file_feedback(reader.columns(), path);
  std::vector<TrialRecord> records;
  for (std::vector<std::string> row; reader.next(row);) {
    records.push_back(trial_from_row(row, reader.columns(), path, records.size() + 1));
  }
  return records;
}

namespace {

std::vector<std::string> curve_columns(int points) {
  std::vector<std::string> columns{"arm", "level_index", "trial"};
  for (int i = 0; i < points; ++i) columns.push_back("d" + std::to_string(i));
  return columns;
}

std::vector<std::string> curve_row(const TrialRecord& r, int points) {
  std::vector<std::string> row{r.arm, std::to_string(r.level_index), std::to_string(r.trial)};
  for (int i = 0; i < points; ++i) {
    row.push_back(i < static_cast<int>(r.deviation_curve.size())
                      ? format_double(r.deviation_curve[static_cast<std::size_t>(i)])
                      : "");
  }
  return row;
}

}  // namespace

// deviation_curves.csv's header (arm, level_index, trial, d0, ...); else
// FileError.
void check_curve_columns(const std::vector<std::string>& c, const std::filesystem::path& path) {
  if (c.size() < 3 || c[0] != "arm" || c[1] != "level_index" || c[2] != "trial") {
    throw FileError(path.string() +
                    ":1: not a gaitlab deviation_curves.csv (arm, level_index, trial, d0, d1, "
                    "...)");
  }
}

CurveRow curve_from_row(const std::vector<std::string>& row,
                        const std::vector<std::string>& columns, const std::filesystem::path& path,
                        std::size_t number) {
  const auto where = [&](std::size_t c) {
    return [&, c] { return cell_place(path, number, columns[c]); };
  };
  CurveRow r{row[0], cell_index(row[1], where(1)), cell_index(row[2], where(2)), {}};
  for (std::size_t c = 3; c < row.size() && !row[c].empty(); ++c) {
    r.values.push_back(*cell_number(row[c], where(c)));
  }
  return r;
}

void read_deviation_curves_csv(const std::filesystem::path& path,
                               std::vector<TrialRecord>& records) {
  CsvReader reader(path);
  check_curve_columns(reader.columns(), path);
  std::map<std::tuple<std::string, int, int>, std::vector<double>> curves;
  std::size_t number = 0;
  for (std::vector<std::string> row; reader.next(row);) {
    CurveRow r = curve_from_row(row, reader.columns(), path, ++number);
    if (!curves.emplace(std::tuple(r.arm, r.level_index, r.trial), std::move(r.values)).second) {
      throw FileError(path.string() + ": data row " + std::to_string(number) +
                      ": a trial's curve twice");
    }
  }
  for (TrialRecord& r : records) {
    const auto it = curves.find({r.arm, r.level_index, r.trial});
    if (it != curves.end()) r.deviation_curve = it->second;
  }
}

std::size_t write_trial_files(const std::filesystem::path& out, bool feedback, int points,
                              const std::function<void(const StudyRecordSink&)>& produce) {
  std::size_t written = 0;
  bool any_loop = false;
  write_file_atomically(out / "trials.csv", [&](std::ostream& trials) {
    write_file_atomically(out / "deviation_curves.csv", [&](std::ostream& curves) {
      write_csv_line(trials, trial_columns(feedback));
      write_csv_line(curves, curve_columns(points));
      produce([&](const TrialRecord& r) {
        if (r.feedback_share && !feedback) {
          throw std::logic_error("study files: a closed-loop trial in a study without loops");
        }
        any_loop = any_loop || r.feedback_share.has_value();
        write_csv_line(trials, trial_row(r, feedback));
        if (r.side == StudySide::direct) write_csv_line(curves, curve_row(r, points));
        ++written;
      });
      // The closed-loop columns appear exactly when a trial ran a loop.
      if (feedback && !any_loop && written > 0) {
        throw std::logic_error("study files: loop columns but no closed-loop trial");
      }
    });
  });
  return written;
}

}  // namespace gaitlab
