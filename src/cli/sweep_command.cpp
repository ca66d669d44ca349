// gaitlab sweep: the first step over a range of speeds (the paper's 1.0-2.5
// m/s), one row per speed.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/command.hpp"
#include "experiments/first_step_analysis.hpp"
#include "io/number_lists.hpp"
#include "io/result_directory.hpp"
#include "optim/speed_sweep.hpp"
#include "options/first_step_options.hpp"
#include "results/sweep_files.hpp"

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
  o.add(first_step_problem_options()).add(model_options()).add(solver_options());
  return o;
}

int run(const po::variables_map& vm, const Context& context) {
  const auto began = std::chrono::steady_clock::now();
  const ModelSource model = model_from(vm, context);
  const FirstStepDefinition base = first_step_definition_from(vm);
  SpeedSweepSettings sweep;
  sweep.solver = solver_options_from(vm);
  sweep.starts = multistart_settings_from(vm);
  sweep.threads = sweep.starts.threads;
  sweep.seed_from_neighbours = vm["neighbour-starts"].as<bool>();
  const std::vector<double> speeds = as_option_error(
      "speeds", [&] { return parse_steps(vm["speeds"].as<std::string>(), "--speeds"); });
  const std::filesystem::path out = vm["out"].as<std::string>();
  ResultDirectory set(out, context.reads({}, model.inputs));

  // Problems are built (and validated) before any solving starts.
  std::vector<FirstStepProblem> problems;
  for (double v : speeds) {
    FirstStepDefinition d = base;
    d.speed = v;
    problems.emplace_back(with_foot_options(vm, model.model), d);
  }
  const SpeedSweepResult result = solve_speed_sweep(problems, sweep);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  std::vector<FirstStepAnalysis> analyses;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    analyses.push_back(analyse_first_step(problems[i], result.solutions[i]));
  }
  write_sweep_result(set.path(), context.record("sweep", sweep.starts.seed, model.inputs), problems,
                     result, analyses, sweep, seconds);
  set.commit();

  std::printf("sweep: %zu speeds, %s, %d starts each", speeds.size(),
              algorithm_name(sweep.solver.algorithm).c_str(), sweep.starts.starts);
  if (sweep.seed_from_neighbours) {
    std::printf(" and neighbours' optima (%d improving passes)", result.neighbour_passes);
  }
  std::printf(", %.1f s\n", seconds);
  std::printf("  %6s %7s %7s %10s %8s %8s  %s\n", "v m/s", "tf s", "X2 m", "J", "T1 peak", "hip m",
              "status");
  int infeasible = 0;
  for (std::size_t i = 0; i < speeds.size(); ++i) {
    const FirstStepReport& r = result.solutions[i].report;
    const SolveResult& best = result.solutions[i].search.best;
    infeasible += !is_feasible(best.status);
    std::printf("  %6.3g %7.4g %7.4g %10.6g %8.1f %8.4g  %s\n", speeds[i], r.duration,
                r.step_length, r.cost, r.peak_torque[0].magnitude, r.lowest_hip.minimum,
                status_name(best.status).c_str());
  }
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
