#include "results/study_files.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <queue>
#include <stdexcept>
#include <tuple>

#include "io/atomic_file.hpp"
#include "io/file_error.hpp"
#include "io/numeric_csv.hpp"
#include "io/text_csv.hpp"
#include "optim/problem_presets.hpp"
#include "results/first_step_files.hpp"
#include "results/inverse_files.hpp"
#include "results/sensitivity_files.hpp"
#include "results/simulation_files.hpp"

namespace gaitlab {
namespace {

std::string cell(const std::optional<double>& v) { return v ? format_double(*v) : ""; }

// Closed-loop arms add two columns after the message (open-loop studies
// keep the columns they always had).
constexpr const char* kFeedbackColumns[] = {"feedback_torque_share", "torque_limit_share"};

std::vector<std::string> trial_columns(bool feedback = false) {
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

}  // namespace

ColumnKind trial_column_kind(const std::string& column) {
  if (column == "level_index" || column == "trial") return ColumnKind::integer;
  for (const char* text : {"arm", "side", "status", "first_violation", "worst_joint", "message"}) {
    if (column == text) return ColumnKind::text;
  }
  return ColumnKind::number;
}

namespace {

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

namespace {

// A cell's number: its whole text, from_chars (no locale, no "0x", no
// trailing text); "" when the cell is empty. where() names the cell, called
// only for the error (merges read millions of cells).
template <typename Where>
std::optional<double> cell_number(const std::string& s, const Where& where) {
  if (s.empty()) return std::nullopt;
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
    throw FileError(where() + ": '" + one_line(s) + "' is not a finite number");
  }
  return v;
}

// An index cell (level_index, trial): a whole number 0 .. 2^31 - 1, checked
// before the cast (1e300 or -1 cast to int is undefined).
template <typename Where>
int cell_index(const std::string& s, const Where& where) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || v < 0) {
    throw FileError(where() + ": '" + one_line(s) +
                    "' is not an index (a whole number 0 .. 2147483647)");
  }
  return v;
}

// "PATH: data row N, column 'NAME'", for a cell's error.
std::string cell_place(const std::filesystem::path& path, std::size_t row,
                       const std::string& column) {
  return path.string() + ": data row " + std::to_string(row) + ", column '" + one_line(column) +
         "'";
}

}  // namespace

namespace {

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

}  // namespace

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

namespace {

// deviation_curves.csv's header (arm, level_index, trial, d0, ...); else
// FileError.
void check_curve_columns(const std::vector<std::string>& c, const std::filesystem::path& path) {
  if (c.size() < 3 || c[0] != "arm" || c[1] != "level_index" || c[2] != "trial") {
    throw FileError(path.string() +
                    ":1: not a gaitlab deviation_curves.csv (arm, level_index, trial, d0, d1, "
                    "...)");
  }
}

// Data row `number` (1-based) of deviation_curves.csv: whose trial, and its
// values up to the first empty cell (where the run ended).
struct CurveRow {
  std::string arm;
  int level_index = 0, trial = 0;
  std::vector<double> values;
};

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

}  // namespace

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

StudyTable summary_table(const std::vector<SummaryRow>& rows) {
  using enum ColumnKind;
  StudyTable out{
      {{"arm", "side", "level", "metric", "n", "mean", "median", "p95", "rate", "rate_low",
        "rate_high"},
       {}},
      {text, text, number, text, integer, number, number, number, number, number, number}};
  for (const SummaryRow& r : rows) {
    out.table.rows.push_back({r.arm, study_side_name(r.side), format_double(r.level), r.metric,
                              std::to_string(r.n), cell(r.mean), cell(r.median), cell(r.p95),
                              cell(r.rate), cell(r.rate_low), cell(r.rate_high)});
  }
  return out;
}

void write_summary_csv(const std::filesystem::path& path, const std::vector<SummaryRow>& rows) {
  write_text_csv(path, summary_table(rows).table);
}

Json trial_floor_json(const StudyContext::TrialFloor& floor) {
  return {{"trial", 0},
          {"rtol", floor.rtol},
          {"atol", floor.atol},
          {"steps", floor.steps},
          {"tight_steps", floor.tight_steps},
          {"floor_deg", floor.floor_deg}};
}

Json study_floors_json(const StudyContext& context) {
  const StudyDefinition& study = context.study();
  Json floors = Json::object();
  Json unperturbed = Json::object();
  bool direct = false;
  for (std::size_t a = 0; a < study.arms.size(); ++a) {
    const TrialRecord r = context.unperturbed(a);
    Json j = {{"side", study_side_name(r.side)}};
    if (r.side == StudySide::direct) {
      direct = true;
      j.update({{"status", r.status},
                {"end_t", r.end_time.value_or(0)},
                {"max_deviation_deg", r.max_deviation.value_or(0)},
                {"final_deviation_deg", r.final_deviation.value_or(0)}});
    } else {
      std::vector<double> rms, own;
      for (std::size_t k = 0; k < 5; ++k) {
        rms.push_back(r.rms_error[k].value_or(0));
        own.push_back(r.own_relative_rms_error[k].value_or(0));
      }
      j.update({{"rms_error_Nm", rms},
                {"own_relative_rms_error", own},
                {"relative_rms_error", r.relative_rms_error.value_or(0)},
                {"interior_relative_rms_error", r.interior_relative_rms_error.value_or(0)},
                {"worst_joint_relative_rms_error", r.worst_joint_relative_rms_error.value_or(0)}});
    }
    unperturbed[study.arms[a].name] = j;
  }
  if (direct) {
    floors["integration"] =
        numerical_floor_json(numerical_floor(context.model(), context.plan(), study.replay, 100),
                             study.replay.integrator);
  }
  floors["unperturbed"] = unperturbed;
  // Each direct arm's trial 0 at the first level above 0, against the same
  // trial at 1/100 of its tolerances: the floor of a perturbed trial, open or
  // closed loop, at the tolerance the arm integrates at (a loop's
  // tolerance factor included).
  const auto level =
      std::find_if(study.levels.begin(), study.levels.end(), [](double l) { return l > 0; });
  if (direct && level != study.levels.end()) {
    const auto level_index = static_cast<std::size_t>(level - study.levels.begin());
    Json trials = Json::object();
    for (std::size_t a = 0; a < study.arms.size(); ++a) {
      const StudyArm& arm = study.arms[a];
      if (arm.side != StudySide::direct) continue;
      Json floor = trial_floor_json(context.trial_floor(a, level_index, 0));
      floor["level"] = *level;
      trials[arm.name] = floor;
    }
    floors["trials"] = trials;
  }
  return floors;
}

Json study_json(const StudyDefinition& s) {
  Json arms = Json::array();
  for (const StudyArm& a : s.arms) {
    Json arm = {{"name", a.name}, {"side", study_side_name(a.side)}};
    if (a.side == StudySide::direct) {
      const DirectPerturbation& d = a.direct;
      arm["torque_noise"] = d.torque_noise;
      arm["torque_cutoff_hz"] = d.torque_cutoff;
      arm["torque_bias"] = d.torque_bias;
      arm["torque_gain"] = d.torque_gain;
      arm["torque_units"] = d.torque_absolute ? "absolute" : "relative";
      arm["model_error"] = d.model_error;
      arm["model_distribution"] = d.model_uniform ? "uniform" : "gaussian";
      arm["initial_angle"] = d.initial_angle;
      arm["initial_rate"] = d.initial_rate;
      if (d.feedback.active()) {
        Json f = feedback_settings_json(d.feedback);
        f.erase("sensor_seed");  // drawn per trial
        arm["feedback"] = f;
      }
    } else {
      const InversePerturbation& i = a.inverse;
      arm["angle_noise"] = i.angle_noise;
      arm["angle_units"] = i.angle_degrees ? "degrees" : "relative";
      arm.update(differentiation_settings_json(i.method, i.settings));
    }
    arms.push_back(arm);
  }
  Json j = {{"name", s.name},
            {"levels", s.levels},
            {"trials", s.trials},
            {"seed", s.seed},
            {"fs", s.sample_rate},
            {"record_margins_s", {{"before", s.margins.before}, {"after", s.margins.after}}},
            {"torque_input", replay_input_name(s.replay.input)},
            {"interpolation", interpolation_name(s.replay.interpolation)},
            {"output_points", s.replay.output_points},
            {"integrator", integrator_settings_json(s.replay.integrator)},
            {"events", event_settings_json(s.replay.events)},
            {"arms", arms}};
  if (s.linear) {
    j["linear"] = {{"integrator", integrator_settings_json(s.linear_settings.integrator)},
                   {"substeps", s.linear_settings.substeps},
                   {"draws", s.linear_settings.draws},
                   {"seed", s.linear_settings.seed}};
  }
  return j;
}

namespace {

std::vector<double> values(const Vector5& v) { return {v.begin(), v.end()}; }

Json measured_record_json(const MeasuredRecord& r) {
  return {{"samples", r.t.size()},
          {"step_samples", r.step_end - r.step_begin},
          {"before", r.before_source},
          {"after", r.after_source},
          {"interior", "the step's samples with " + format_double(kInteriorFraction) +
                           " tf <= t <= " + format_double(1 - kInteriorFraction) + " tf"}};
}

}  // namespace

PlanFile study_plan(const PlanSource& source, const std::filesystem::path& out,
                    ResultRecord record) {
  if (source.directory) return read_plan_file(*source.directory);
  FirstStepDefinition d = problem_preset(kDefaultProblem);
  d.speed = source.speed.value();
  const FirstStepProblem problem(FiveLinkModel(), d);
  const auto began = std::chrono::steady_clock::now();
  const FirstStepSolution solution =
      solve_first_step(problem, SolverOptions{}, MultiStartSettings{});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  if (!is_feasible(solution.search.best.status)) {
    throw std::runtime_error("the plan for v = " + format_double(d.speed) + " m/s is infeasible: " +
                             worst_violation(problem, solution.search.best.x));
  }
  record.command = "study (plan)";
  write_first_step_result(out / "plan", record, problem, solution, SolverOptions{},
                          MultiStartSettings{}, seconds);
  return read_plan_file(out / "plan");
}

namespace {

// Each direct arm's prediction per level, and its summary rows:
// linear_exceeds_1deg (rate: the largest share of draws at or above 1 deg;
// median: the predicted median's first crossing of 1 deg) and
// linear_deviation_deg_at_*pct_tf (median, p95).
std::vector<SummaryRow> linear_rows(const StudyContext& context,
                                    std::vector<ArmPrediction>& predictions) {
  const StudyDefinition& study = context.study();
  std::vector<SummaryRow> rows;
  const auto draws = static_cast<std::size_t>(study.linear_settings.draws);
  for (std::size_t a = 0; a < study.arms.size(); ++a) {
    if (study.arms[a].side != StudySide::direct) continue;
    ArmPrediction p{study.arms[a].name, linear_response(context, a, study.linear_settings), {}};
    for (double level : study.levels) {
      const DeviationPrediction d = predict_deviation(p.response, level, study.linear_settings);
      rows.push_back({p.arm,
                      StudySide::direct,
                      level,
                      "linear_exceeds_1deg",
                      draws,
                      {},
                      d.median_time_to_1deg,
                      {},
                      d.rate_exceeds_1deg,
                      {},
                      {}});
      for (int percent : kFixedPercents) {
        const std::size_t i = percent_index(percent, study.replay.output_points);
        SummaryRow row{p.arm, StudySide::direct,
                       level, "linear_" + at_percent(percent),
                       draws, {},
                       {},    {},
                       {},    {},
                       {}};
        if (i < d.t.size()) {
          row.median = d.median[i];
          row.p95 = d.p95[i];
        }
        rows.push_back(row);
      }
      p.levels.push_back(d);
    }
    predictions.push_back(std::move(p));
  }
  return rows;
}

}  // namespace

namespace {

// trials.csv and deviation_curves.csv written row by row as `produce` hands
// records to its sink, in the study's order, and the summary built beside
// them; both files are renamed into place when produce returns (and
// removed if it throws).
struct TrialFiles {
  std::size_t trials = 0;
  std::vector<SummaryRow> summary;
};
using RecordSink = std::function<void(const TrialRecord&)>;

TrialFiles write_trial_files(const std::filesystem::path& out, bool feedback, int points,
                             const StudyDefinition* fixed_times,
                             const std::function<void(const RecordSink&)>& produce) {
  TrialFiles files;
  SummaryBuilder summary(fixed_times);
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
        summary.add(r);
        ++files.trials;
      });
      // The closed-loop columns appear exactly when a trial ran a loop.
      if (feedback && !any_loop && files.trials > 0) {
        throw std::logic_error("study files: loop columns but no closed-loop trial");
      }
    });
  });
  files.summary = summary.finish();
  return files;
}

// summary.csv (with linear = on the prediction's rows and linear.csv) and
// study.json, after the trials' files.
void write_study_summary(const std::filesystem::path& out, ResultRecord record,
                         const StudyContext& context, std::vector<SummaryRow> rows,
                         const RunSettings& run, std::size_t trials, double seconds) {
  const StudyDefinition& study = context.study();
  if (study.linear) {
    std::vector<ArmPrediction> predictions;
    const std::vector<SummaryRow> linear = linear_rows(context, predictions);
    rows.insert(rows.end(), linear.begin(), linear.end());
    write_prediction_csv(out / "linear.csv", predictions);
  }
  write_summary_csv(out / "summary.csv", rows);
  record.settings = {
      {"study", study_json(study)},
      {"run",
       {{"threads", run.threads},
        {"shard", std::to_string(run.shard.index) + "/" + std::to_string(run.shard.count)}}}};
  const Json result = {{"record", record_json(record)},
                       {"plan_tf", context.plan().duration()},
                       {"scales",
                        {{"torque_rms_Nm", values(context.torque_rms())},
                         {"angle_rms_rad", context.angle_rms()},
                         {"plan_peak_torque_Nm", context.plan_peak_torque()},
                         {"plan_joint_peak_torque_Nm", values(context.plan_joint_peak_torque())}}},
                       {"measured_record", measured_record_json(context.record())},
                       {"floors", study_floors_json(context)},
                       {"run",
                        {{"trials", trials},
                         {"wall_time_s", seconds},
                         {"trials_per_second", trials / std::max(seconds, 1e-9)}}}};
  write_json_file(out / "study.json", result);
}

// Whether any trial of this shard runs a loop (the trials.csv columns).
bool shard_has_loops(const StudyDefinition& study, const Shard& shard) {
  for (std::size_t a = 0; a < study.arms.size(); ++a) {
    const StudyArm& arm = study.arms[a];
    const bool loop = arm.side == StudySide::direct &&
                      (arm.direct.feedback.active() || study.replay.feedback.active());
    if (loop && shard_trials_of_arm(study, shard, a) > 0) return true;
  }
  return false;
}

}  // namespace

void write_study_result(const std::filesystem::path& out, ResultRecord record,
                        const StudyContext& context, const std::vector<TrialRecord>& records,
                        const RunSettings& run, double seconds) {
  const StudyDefinition& study = context.study();
  TrialFiles files =
      write_trial_files(out, any_feedback(records), study.replay.output_points,
                        study.linear ? &study : nullptr, [&](const RecordSink& sink) {
                          for (const TrialRecord& r : records) sink(r);
                        });
  write_study_summary(out, std::move(record), context, std::move(files.summary), run, files.trials,
                      seconds);
}

namespace {

// What trials.csv and deviation_curves.csv will take, from above: a trial
// row is under 600 bytes (45 cells, most of them empty or shortest-round-
// trip numbers of at most 24 characters, and a message), a curve value
// under 25 bytes with its comma.
std::uintmax_t study_file_bytes(const StudyDefinition& study, const Shard& shard) {
  std::uintmax_t bytes = 0;
  for (std::size_t a = 0; a < study.arms.size(); ++a) {
    std::uintmax_t per_trial = 600;
    if (study.arms[a].side == StudySide::direct) {
      per_trial += 64 + 25 * static_cast<std::uintmax_t>(std::max(0, study.replay.output_points));
    }
    bytes += shard_trials_of_arm(study, shard, a) * per_trial;
  }
  return bytes;
}

}  // namespace

StudyRunResult run_study(const std::filesystem::path& out, ResultRecord record,
                         const StudyContext& context, const RunSettings& run) {
  const StudyDefinition& study = context.study();
  // Memory no longer bounds a study; the disk does: refuse at once what
  // would fill it rather than fail after hours.
  std::error_code ec;
  const std::filesystem::space_info space = std::filesystem::space(out, ec);
  const std::uintmax_t bytes = study_file_bytes(study, run.shard);
  if (!ec && bytes > space.available) {
    throw std::invalid_argument(
        "study: " + std::to_string(study.arms.size()) + " arms x " +
        std::to_string(study.levels.size()) + " levels x " + std::to_string(study.trials) +
        " trials in " + std::to_string(run.shard.count) + " part(s) would write ~" +
        std::to_string(bytes >> 20) + " MiB per part, more than the " +
        std::to_string(space.available >> 20) + " MiB free on the disk of " + out.string() +
        ": fewer trials or output points, or --shard I/N with the parts on other disks");
  }
  const auto began = std::chrono::steady_clock::now();
  TrialFiles files =
      write_trial_files(out, shard_has_loops(study, run.shard), study.replay.output_points,
                        study.linear ? &study : nullptr, [&](const RecordSink& sink) {
                          stream_trials(context, run, [&](TrialRecord&& r) { sink(r); });
                        });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  write_study_summary(out, std::move(record), context, std::move(files.summary), run, files.trials,
                      seconds);
  return {files.trials, seconds};
}

namespace {

// The study definition back from study.json (levels, trials and the arms'
// names are what sorting and summarizing need).
StudyDefinition definition_from(const Json& study) {
  StudyDefinition s;
  s.levels = study.at("levels").get<std::vector<double>>();
  s.trials = study.at("trials").get<int>();
  for (const Json& arm : study.at("arms")) {
    StudyArm a;
    a.name = arm.at("name").get<std::string>();
    a.side = parse_study_side(arm.at("side").get<std::string>());
    s.arms.push_back(a);
  }
  return s;
}

// The plan's content hash in a part's record (the plan, not its path: the
// same plan by two paths is one plan; a plan re-optimised in place is not).
std::string plan_hash(const ResultRecord& r) {
  for (const InputFile& f : r.inputs) {
    if (f.role == "plan") return f.sha1;
  }
  return "";
}

}  // namespace

namespace {

// One part as merge reads it: its study.json, its record and shard, and
// its trials.csv and deviation_curves.csv read one trial ahead.
struct StudyPart {
  std::filesystem::path dir;
  Json result;
  ResultRecord record;
  Shard shard;
  std::unique_ptr<CsvReader> trials, curves;
  bool feedback = false;
  std::size_t rows = 0, curve_rows = 0;  // data rows read
  std::optional<CurveRow> curve;         // the next curve row, if any
  std::optional<TrialRecord> head;       // the next trial, its curve filled
  std::size_t head_index = 0;            // its global index in the study
};

StudyPart read_study_part(const std::filesystem::path& dir) {
  StudyPart p;
  p.dir = dir;
  const std::filesystem::path json = dir / "study.json";
  named_with_file(json, [&] {
    p.result = read_json_file(json);
    p.record = read_record(p.result, json.string());
    const std::string shard = p.record.settings.at("run").at("shard").get<std::string>();
    try {
      p.shard = parse_shard(shard);
    } catch (const std::invalid_argument&) {
      throw FileError(json.string() + ": record.settings.run.shard '" + shard + "' is not I/N");
    }
    p.result.at("run").at("wall_time_s").get<double>();
  });
  return p;
}

// The next curve row of the part, if any.
void next_curve(StudyPart& p) {
  std::vector<std::string> cells;
  p.curve.reset();
  if (p.curves->next(cells)) {
    p.curve =
        curve_from_row(cells, p.curves->columns(), p.dir / "deviation_curves.csv", ++p.curve_rows);
  }
}

void open_part_files(StudyPart& p) {
  const std::filesystem::path trials = p.dir / "trials.csv",
                              curves = p.dir / "deviation_curves.csv";
  // 4 KiB buffers: two readers per part, a thousand parts in ~8 MB.
  constexpr std::size_t kBuffer = 4096;
  p.trials = std::make_unique<CsvReader>(trials, kBuffer);
  p.feedback = trial_file_feedback(p.trials->columns(), trials);
  p.curves = std::make_unique<CsvReader>(curves, kBuffer);
  check_curve_columns(p.curves->columns(), curves);
  next_curve(p);
}

// The part's next trial into head (none at the end), checked: one of the
// study's and of the part's shard (a known arm on its side, a level index
// and trial in range whose level is the study's, a global index the shard
// runs), after the one before it in the study's order; its curve the next
// curve row when that row is the trial's.
void advance(StudyPart& part, const StudyDefinition& study) {
  const std::filesystem::path file = part.dir / "trials.csv";
  std::vector<std::string> cells;
  if (!part.trials->next(cells)) {
    part.head.reset();
    if (part.curve) {
      throw FileError((part.dir / "deviation_curves.csv").string() + ": data row " +
                      std::to_string(part.curve_rows) +
                      ": a curve of no trial in trials.csv, or out of its order");
    }
    return;
  }
  ++part.rows;
  TrialRecord t = trial_from_row(cells, part.trials->columns(), file, part.rows);
  const auto where = [&] {
    return file.string() + ": data row " + std::to_string(part.rows) + ": ";
  };
  const std::size_t per_arm = study.levels.size() * static_cast<std::size_t>(study.trials);
  std::size_t arm = 0;
  while (arm < study.arms.size() && study.arms[arm].name != t.arm) ++arm;
  if (arm == study.arms.size() || study.arms[arm].side != t.side) {
    throw FileError(where() + "arm '" + one_line(t.arm) + "' (" + study_side_name(t.side) +
                    ") is not one of the study's");
  }
  if (static_cast<std::size_t>(t.level_index) >= study.levels.size() ||
      t.level != study.levels[static_cast<std::size_t>(t.level_index)]) {
    throw FileError(where() + "level_index " + std::to_string(t.level_index) + " (level " +
                    format_double(t.level) + ") is not one of the study's " +
                    std::to_string(study.levels.size()) + " levels");
  }
  if (t.trial >= study.trials) {
    throw FileError(where() + "trial " + std::to_string(t.trial) + " is beyond the study's " +
                    std::to_string(study.trials) + " trials per level");
  }
  const std::size_t global = arm * per_arm +
                             static_cast<std::size_t>(t.level_index) * study.trials +
                             static_cast<std::size_t>(t.trial);
  if (global % part.shard.count != static_cast<std::size_t>(part.shard.index)) {
    throw FileError(where() + "a trial of another shard than the part's " +
                    std::to_string(part.shard.index) + "/" + std::to_string(part.shard.count));
  }
  if (part.rows > 1 && global <= part.head_index) {  // head_index: the row above
    throw FileError(where() + "trial " + std::to_string(t.trial) + " of arm " + t.arm + ", level " +
                    format_double(t.level) +
                    (global == part.head_index ? " appears twice"
                                               : " comes before the row above it in the "
                                                 "study's order (arm, level, trial)"));
  }
  const std::optional<CurveRow>& curve = part.curve;
  if (t.side == StudySide::direct && curve && curve->arm == t.arm &&
      curve->level_index == t.level_index && curve->trial == t.trial) {
    t.deviation_curve = std::move(part.curve->values);
    next_curve(part);
  }
  part.head = std::move(t);
  part.head_index = global;
}

// A merge holds two open files per part: the soft limit raised to the hard
// one when that is needed, a clear error when even that is too few.
void ensure_open_files(std::size_t parts) {
  const rlim_t needed = 2 * static_cast<rlim_t>(parts) + 64;
  rlimit limit{};
  if (::getrlimit(RLIMIT_NOFILE, &limit) != 0 || limit.rlim_cur >= needed) return;
  if (limit.rlim_max != RLIM_INFINITY && limit.rlim_max < needed) {
    throw FileError("merge: " + std::to_string(parts) + " parts need " + std::to_string(needed) +
                    " open files, more than this system allows (" + std::to_string(limit.rlim_max) +
                    ", ulimit -Hn): merge fewer parts");
  }
  limit.rlim_cur = needed;
  ::setrlimit(RLIMIT_NOFILE, &limit);
}

// The parts are the shards 0 .. N-1 of one N, each once: a duplicate or a
// different N is an error; a missing shard is one unless allowed.
std::vector<int> check_shards(const std::vector<StudyPart>& parts, bool allow_incomplete) {
  const int count = parts.front().shard.count;
  std::vector<const StudyPart*> seen(static_cast<std::size_t>(count), nullptr);
  for (const StudyPart& p : parts) {
    const std::string shard = std::to_string(p.shard.index) + "/" + std::to_string(p.shard.count);
    if (p.shard.count != count) {
      throw FileError((p.dir / "study.json").string() + ": shard " + shard + ", but " +
                      (parts.front().dir / "study.json").string() + " is of " +
                      std::to_string(count) + " shards");
    }
    const StudyPart*& slot = seen[static_cast<std::size_t>(p.shard.index)];
    if (slot) {
      throw FileError((p.dir / "study.json").string() + ": shard " + shard + " again (also " +
                      slot->dir.string() + ")");
    }
    slot = &p;
  }
  std::vector<int> missing;
  for (int i = 0; i < count; ++i) {
    if (!seen[static_cast<std::size_t>(i)]) missing.push_back(i);
  }
  if (!missing.empty() && !allow_incomplete) {
    std::string list;
    for (int i : missing)
      list += (list.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(count);
    throw FileError("merge: shard(s) " + list + " missing (merge all " + std::to_string(count) +
                    " parts, or pass --allow-incomplete for a partial study)");
  }
  return missing;
}

}  // namespace

MergeSummary merge_study_parts(const std::vector<std::filesystem::path>& parts,
                               const std::filesystem::path& out, ResultRecord record,
                               bool allow_incomplete) {
  if (parts.empty()) throw std::invalid_argument("merge: no parts");
  // Each part's study.json checked against the first's as it is read; of
  // the others only the shard and the wall time are kept (a thousand
  // records would be tens of MB).
  std::vector<StudyPart> read;
  Json shards = Json::array();
  double seconds = 0;
  read.reserve(parts.size());
  for (const std::filesystem::path& dir : parts) {
    StudyPart p = read_study_part(dir);
    if (!read.empty()) {
      const StudyPart& first = read.front();
      if (p.record.settings.at("study") != first.record.settings.at("study")) {
        throw FileError((p.dir / "study.json").string() + ": a different study from " +
                        (first.dir / "study.json").string());
      }
      if (plan_hash(p.record) != plan_hash(first.record)) {
        throw FileError((p.dir / "study.json").string() + ": a different plan (by content) from " +
                        (first.dir / "study.json").string());
      }
    }
    shards.push_back(p.record.settings.at("run").at("shard"));
    seconds += p.result.at("run").at("wall_time_s").get<double>();
    if (!read.empty()) {
      p.result = Json();
      p.record = ResultRecord{};
    }
    read.push_back(std::move(p));
  }
  const StudyPart& first = read.front();
  const Json& study_settings = first.record.settings.at("study");
  StudyDefinition study =
      named_with_file(first.dir / "study.json", [&] { return definition_from(study_settings); });
  study.replay.output_points = study_settings.at("output_points").get<int>();
  MergeSummary summary;
  summary.missing_shards = check_shards(read, allow_incomplete);
  // Every part's first trial before anything is written: an unreadable or
  // empty part fails here; a bad row further on fails the merge, whose
  // result directory is then never committed.
  ensure_open_files(read.size());
  bool feedback = false;
  for (StudyPart& p : read) {
    open_part_files(p);
    advance(p, study);
    if (!p.head) {
      throw FileError((p.dir / "trials.csv").string() +
                      ": holds no trials (a header alone: an interrupted or empty part)");
    }
    feedback = feedback || p.feedback;
  }
  // The parts' trials in the study's order: each part is in that order, so
  // the next trial is the least of the parts' next ones.
  TrialFiles files = write_trial_files(
      out, feedback, study.replay.output_points,
      study_settings.contains("linear") ? &study : nullptr, [&](const RecordSink& sink) {
        using Next = std::pair<std::size_t, std::size_t>;  // global index, part
        std::priority_queue<Next, std::vector<Next>, std::greater<>> next;
        for (std::size_t p = 0; p < read.size(); ++p) next.emplace(read[p].head_index, p);
        while (!next.empty()) {
          const std::size_t i = next.top().second;
          next.pop();
          sink(*read[i].head);
          advance(read[i], study);
          if (read[i].head) next.emplace(read[i].head_index, i);
        }
      });
  summary.trials = files.trials;
  summary.expected = study.arms.size() * study.levels.size() * study.trials;
  std::vector<SummaryRow> rows = std::move(files.summary);
  if (study_settings.contains("linear")) {
    // The prediction's rows and linear.csv depend on the study and plan
    // alone, the same in every part.
    const TextTable part = read_text_csv(first.dir / "summary.csv");
    for (const auto& cells : part.rows) {
      if (cells.at(part.column("metric")).rfind("linear_", 0) != 0) continue;
      const std::string where = (first.dir / "summary.csv").string();
      const auto number = [&](const char* c) {
        return cell_number(cells.at(part.column(c)), [&] { return where; });
      };
      rows.push_back({cells.at(part.column("arm")), StudySide::direct, *number("level"),
                      cells.at(part.column("metric")), static_cast<std::size_t>(*number("n")),
                      number("mean"), number("median"), number("p95"), number("rate"),
                      number("rate_low"), number("rate_high")});
    }
    write_text_csv(out / "linear.csv", read_text_csv(first.dir / "linear.csv"));
  }
  write_summary_csv(out / "summary.csv", rows);
  // The parts' own record (their study and plan), as the merge's settings.
  record.settings = first.record.settings;
  record.inputs.insert(record.inputs.begin(), first.record.inputs.begin(),
                       first.record.inputs.end());
  Json merged = first.result;
  merged["record"] = record_json(record);
  merged["run"] = {{"parts", Json::array()},
                   {"shards", shards},
                   {"missing_shards", summary.missing_shards},
                   {"trials", files.trials},
                   {"complete", summary.trials == summary.expected},
                   {"wall_time_s_summed", seconds}};
  for (const std::filesystem::path& p : parts) merged["run"]["parts"].push_back(p.string());
  write_json_file(out / "study.json", merged);
  return summary;
}

}  // namespace gaitlab
