// gaitlab sweep: the first step over a range of speeds (the paper's 1.0-2.5
// m/s), one row per speed.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/first_step_options.hpp"
#include "io/first_step_summary.hpp"
#include "io/numeric_csv.hpp"
#include "optim/speed_sweep.hpp"
#include "version.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  po::options_description o(
      "gaitlab sweep: the first step at each speed (speeds in parallel, each with its starts in\n"
      "turn, so the rows do not depend on --threads)");
  o.add_options()("speeds", po::value<std::string>()->default_value("1.0:2.5:0.1"),
                  "m/s, FIRST:LAST:STEP or one value")(
      "out", po::value<std::string>()->default_value("results/sweep"),
      "output directory: sweep.csv and sweep.json")(
      "neighbour-starts", po::value<bool>()->default_value(true),
      "also start each speed from its neighbours' optima, until none improves");
  o.add(first_step_problem_options()).add(solver_options());
  return o;
}

int run(const po::variables_map& vm, const Context& context) {
  const auto began = std::chrono::steady_clock::now();
  const FiveLinkModel model = model_from(vm, context);
  const FirstStepDefinition base = first_step_definition_from(vm);
  const SolverOptions solver = solver_options_from(vm);
  SpeedSweepSettings sweep;
  sweep.solver = solver;
  sweep.starts = multistart_settings_from(vm);
  sweep.threads = sweep.starts.threads;
  sweep.seed_from_neighbours = vm["neighbour-starts"].as<bool>();
  const MultiStartSettings& starts = sweep.starts;
  const std::vector<double> speeds = parse_steps(vm["speeds"].as<std::string>(), "speeds");
  const std::filesystem::path out = vm["out"].as<std::string>();

  // Problems are built (and validated) before any solving starts.
  std::vector<FirstStepProblem> problems;
  for (double v : speeds) {
    FirstStepDefinition d = base;
    d.speed = v;
    problems.emplace_back(model, d);
  }
  const SpeedSweepResult result = solve_speed_sweep(problems, sweep);
  const std::vector<FirstStepSolution>& solutions = result.solutions;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();

  NumericTable table;
  table.columns = {"speed",      "tf",       "step_length", "hip_travel",  "J",
                   "T1_peak",    "T2_peak",  "T3_peak",     "T4_peak",     "T6_peak",
                   "lowest_hip", "feasible", "violation",   "evaluations", "seconds"};
  Json rows = Json::array();
  int infeasible = 0;
  std::printf("sweep: %zu speeds, %s, %d starts each", speeds.size(),
              algorithm_name(solver.algorithm).c_str(), starts.starts);
  if (sweep.seed_from_neighbours) {
    std::printf(" and neighbours' optima (%d improving passes)", result.neighbour_passes);
  }
  std::printf(", %.1f s\n", seconds);
  std::printf("  %6s %7s %7s %10s %8s %8s  %s\n", "v m/s", "tf s", "X2 m", "J", "T1 peak", "hip m",
              "status");
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const FirstStepReport& r = solutions[i].report;
    const SolveResult& best = solutions[i].search.best;
    long evaluations = 0;
    double run_seconds = 0;
    for (const SolveResult& s : solutions[i].search.runs) {
      evaluations += s.evaluations;
      run_seconds += s.seconds;
    }
    const bool feasible = is_feasible(best.status);
    infeasible += !feasible;
    std::vector<double> row{speeds[i], r.duration, r.step_length, r.hip_travel, r.cost};
    for (const PeakTorque& p : r.peak_torque) row.push_back(p.magnitude);
    row.insert(row.end(), {r.lowest_hip.minimum, feasible ? 1.0 : 0.0, best.violation,
                           static_cast<double>(evaluations), run_seconds});
    table.rows.push_back(std::move(row));
    rows.push_back(first_step_summary(problems[i], solutions[i], solver, starts, run_seconds));
    std::printf("  %6.3g %7.4g %7.4g %10.6g %8.1f %8.4g  %s\n", speeds[i], r.duration,
                r.step_length, r.cost, r.peak_torque[0].magnitude, r.lowest_hip.minimum,
                status_name(best.status).c_str());
  }
  write_numeric_csv(out / "sweep.csv", table);
  Json summary = {{"gaitlab_version", kVersion},
                  {"command", "sweep"},
                  {"config", options_json(vm)},
                  {"wall_time_s", seconds},
                  {"neighbour_passes", result.neighbour_passes},
                  {"speeds", rows}};
  if (context.config) summary["config_file"] = context.config->string();
  write_json_file(out / "sweep.json", summary);
  std::printf("  wrote %s and %s\n", (out / "sweep.csv").c_str(), (out / "sweep.json").c_str());
  if (infeasible > 0) {
    std::cerr << "gaitlab sweep: " << infeasible << " of " << speeds.size()
              << " speeds infeasible (feasible = 0 in sweep.csv)\n";
    return kExitInfeasible;
  }
  return kExitOk;
}

}  // namespace

Command sweep_command() {
  return {"sweep", "the first step over a range of speeds, one row per speed", options, run};
}

}  // namespace gaitlab::cli
