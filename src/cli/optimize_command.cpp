// gaitlab optimize: the paper's suboptimal first step at one speed.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "cli/command.hpp"
#include "experiments/first_step_analysis.hpp"
#include "io/result_directory.hpp"
#include "optim/plausibility.hpp"
#include "options/first_step_options.hpp"
#include "results/first_step_files.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  po::options_description o("gaitlab optimize: the paper's first step at one speed");
  o.add_options()("out", po::value<std::string>()->default_value("results/first_step"),
                  "output directory: trajectory.csv and summary.json")(
      "samples", po::value<int>()->default_value(201), "rows of trajectory.csv");
  o.add(first_step_problem_options()).add(model_options()).add(solver_options());
  return o;
}

void print_summary(const FirstStepProblem& problem, const FirstStepSolution& s,
                   const FirstStepAnalysis& analysis, double seconds) {
  const FirstStepReport& r = s.report;
  const SolveResult& best = s.search.best;
  std::printf("optimize: v = %.3g m/s, %zu starts (best #%zu), %ld evaluations, %.2f s\n",
              problem.definition().speed, s.search.runs.size(), s.search.best_start,
              total_evaluations(s), seconds);
  if (s.without_torque_limits) {
    std::printf("  from the optimum without the torque limits: J = %.6g (%s)\n",
                s.without_torque_limits->best.cost,
                status_name(s.without_torque_limits->best.status).c_str());
  }
  std::printf("  status %s (%s), J = %.6g, max violation %.2g\n", status_name(best.status).c_str(),
              best.message.c_str(), best.cost, best.violation);
  std::printf(
      "  tf = %.4g s, step length X2(tf) = %.4g m, hip travel %.4g m, lowest hip %.4g m at %.3g "
      "s\n",
      r.duration, r.step_length, r.hip_travel, r.lowest_hip.minimum, r.lowest_hip.time);
  std::printf("  peak |T| (N m):");
  for (Eigen::Index j = 0; j < 5; ++j) {
    std::printf("  T%d %.1f at %.3g s", kLinkNumber[j], r.peak_torque[j].magnitude,
                r.peak_torque[j].time);
  }
  std::printf(
      "\n  margins on %d points: th2-th1 %.2g rad, th3-th4 %.2g rad, Y1 %.2g m, toe %.2g m\n",
      r.fine_points, r.stance_knee.minimum, r.swing_knee.minimum, r.ankle_clearance.minimum,
      r.toe_clearance.minimum);
  if (r.steps.size() > 1) {
    const StepReport& st = r.steps[1];
    std::printf(
        "  steady step (x%d, other leg): T = %.4g s, length %.4g m, mean hip speed %.4g m/s "
        "(rms error %.2g), lowest hip %.4g m, periodicity error %.2g\n",
        problem.definition().steady_steps, st.duration, st.step_length, st.mean_hip_speed,
        st.hip_speed_rms_error, st.lowest_hip.minimum, r.periodicity_error);
  }
  if (analysis.floquet) {
    const double largest = analysis.floquet->largest_modulus;
    std::printf(
        "  Floquet multipliers of the steady step with the leg swap: largest |mu| = %.4g (a "
        "deviation grows %.3gx per step open loop; docs/sensitivity.md)\n",
        largest, largest);
  }
  const Plausibility& human = analysis.plausibility;
  std::printf("  plausibility (* outside the human range, docs/optimizer.md):\n");
  for (const PlausibilityItem& i : human.items) {
    std::printf("    %-34s %8.3g %-6s at %.3g s  (human %s %.3g)%s\n", i.name.c_str(), i.value,
                i.unit, i.time, i.at_least ? ">=" : "<=", i.human, i.outside ? "  *" : "");
  }
  std::printf("  active limits:");
  if (human.active_limits.empty()) std::printf(" none");
  for (const std::string& a : human.active_limits) std::printf(" [%s]", a.c_str());
  std::printf("\n  active bounds:");
  if (r.active_bounds.empty()) std::printf(" none");
  for (const ActiveBound& b : r.active_bounds) {
    std::printf(" %s=%.4g (%s)", b.variable.c_str(), b.value, b.at_lower ? "lower" : "upper");
  }
  std::printf("\n");
}

int run(const po::variables_map& vm, const Context& context) {
  const auto began = std::chrono::steady_clock::now();
  const ModelSource model = model_from(vm, context);
  const FirstStepProblem problem(with_foot_options(vm, model.model),
                                 first_step_definition_from(vm));
  const SolverOptions solver = solver_options_from(vm);
  const MultiStartSettings starts = multistart_settings_from(vm);
  const int samples = vm["samples"].as<int>();
  require(samples >= 2 && samples <= 1'000'000, "samples", "must be in 2..1000000");
  const std::filesystem::path out = vm["out"].as<std::string>();
  ResultDirectory set(out, context.reads({}, model.inputs));

  const FirstStepSolution solution = solve_first_step(problem, solver, starts);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();

  const std::span<const double> x = solution.search.best.x;
  const FirstStepAnalysis analysis = analyse_first_step(problem, solution);
  write_first_step_result(set.path(), context.record("optimize", starts.seed, model.inputs),
                          problem, solution, analysis, solver, starts, seconds, samples);
  set.commit();

  print_summary(problem, solution, analysis, seconds);
  std::printf("  wrote %s and %s\n", (out / "trajectory.csv").c_str(),
              (out / "summary.json").c_str());
  if (solution.search.best.status == SolveStatus::failed) {
    std::cerr << "gaitlab optimize: the solver failed (" << solution.search.best.message << ")\n";
    return kExitFailure;
  }
  if (!is_feasible(solution.search.best.status)) {
    std::cerr << "gaitlab optimize: infeasible at v = " << problem.definition().speed
              << " m/s: " << worst_violation(problem, x) << '\n';
    return kExitInfeasible;
  }
  return kExitOk;
}

}  // namespace

Command optimize_command() {
  return {"optimize", "the paper's suboptimal first step at one speed (inverse dynamics)", options,
          run};
}

}  // namespace gaitlab::cli
