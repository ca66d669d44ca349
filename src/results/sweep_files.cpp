#include "results/sweep_files.hpp"

#include "io/numeric_csv.hpp"
#include "optim/plausibility.hpp"
#include "results/first_step_files.hpp"

namespace gaitlab {

void write_sweep_result(const std::filesystem::path& out, ResultRecord record,
                        const std::vector<FirstStepProblem>& problems,
                        const SpeedSweepResult& result,
                        const std::vector<FirstStepAnalysis>& analyses,
                        const SpeedSweepSettings& settings, double seconds) {
  NumericTable table;
  table.columns = {"speed",      "tf",       "step_length", "hip_travel",  "J",
                   "T1_peak",    "T2_peak",  "T3_peak",     "T4_peak",     "T6_peak",
                   "lowest_hip", "feasible", "violation",   "evaluations", "seconds"};
  // Plausibility (optim/plausibility.hpp), in its items' order and units:
  // the same items for every speed.
  std::vector<Plausibility> human;
  for (const FirstStepAnalysis& a : analyses) human.push_back(a.plausibility);
  for (const PlausibilityItem& item : human.front().items) table.columns.push_back(item.key);
  table.columns.push_back("outside_human");
  Json rows = Json::array();
  std::vector<double> speeds;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const FirstStepSolution& solution = result.solutions[i];
    const FirstStepReport& r = solution.report;
    const SolveResult& best = solution.search.best;
    long evaluations = 0;
    double run_seconds = 0;
    for (const SolveResult& s : solution.search.runs) {
      evaluations += s.evaluations;
      run_seconds += s.seconds;
    }
    const double speed = problems[i].definition().speed;
    speeds.push_back(speed);
    std::vector<double> row{speed, r.duration, r.step_length, r.hip_travel, r.cost};
    for (const PeakTorque& p : r.peak_torque) row.push_back(p.magnitude);
    row.insert(row.end(), {r.lowest_hip.minimum, is_feasible(best.status) ? 1.0 : 0.0,
                           best.violation, static_cast<double>(evaluations), run_seconds});
    for (const PlausibilityItem& item : human[i].items) row.push_back(item.value);
    row.push_back(human[i].outside_count());
    table.add_row(row);
    rows.push_back(first_step_result_json(problems[i], solution, analyses[i], run_seconds));
  }
  write_numeric_csv(out / "sweep.csv", table);
  record.settings =
      first_step_settings_json(problems.front().definition(), settings.solver, settings.starts);
  record.settings["problem"].erase("speed");  // each row's own
  record.settings["speeds_m_s"] = speeds;
  record.settings["neighbour_starts"] = settings.seed_from_neighbours;
  write_json_file(out / "sweep.json", {{"record", record_json(record)},
                                       {"wall_time_s", seconds},
                                       {"neighbour_passes", result.neighbour_passes},
                                       {"speeds", rows}});
}

}  // namespace gaitlab
