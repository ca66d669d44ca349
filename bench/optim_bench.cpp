// Cost of one evaluation of the paper's first-step NLP (issue goal: cost plus
// constraints under 6.5 us at N = 100, K = 2; 20 us with gradients), and how
// it grows with N and K (docs/performance.md).
#include <benchmark/benchmark.h>

#include "optim/first_step_problem.hpp"
#include "optim/first_step_solution.hpp"
#include "optim/problem_presets.hpp"
#include "optim/starts.hpp"

namespace gaitlab {
namespace {

void BM_FirstStepEvaluation(benchmark::State& state) {
  FirstStepDefinition d;
  d.intervals = static_cast<int>(state.range(0));
  d.fourier_terms = static_cast<int>(state.range(1));
  const FirstStepProblem problem(FiveLinkModel(), d);
  std::vector<double> x = problem.nominal_start();
  NlpEvaluation e;
  const bool gradients = state.range(2) != 0;
  for (auto _ : state) {
    x[0] += 1e-12;  // a new point each time, as an optimizer gives
    problem.evaluate(x, gradients, e);
    benchmark::DoNotOptimize(e.cost);
  }
}
BENCHMARK(BM_FirstStepEvaluation)
    ->ArgNames({"N", "K", "gradients"})
    ->ArgsProduct({{40, 100, 200}, {2}, {0, 1}})
    ->ArgsProduct({{100}, {4}, {0, 1}});

// The paper's simplex made to work (issue: 120,000 evaluations in under 2 s):
// Nelder-Mead by penalty continuation from the nominal start, one start.
// Arg: 0 spec, 1 the earlier default reading; N = 100.
void BM_NelderMeadContinuation(benchmark::State& state) {
  FirstStepDefinition d =
      problem_preset(state.range(0) == 0 ? "spec" : "velocity_vector_hip_height_path");
  const FirstStepProblem problem(FiveLinkModel(), d);
  SolverOptions o;
  o.algorithm = Algorithm::nelder_mead;
  o.constraints = ConstraintHandling::continuation;
  o.max_evaluations = 120000;
  SolveResult r;
  for (auto _ : state) r = solve(problem, problem.nominal_start(), o);
  state.SetLabel(std::string(state.range(0) == 0 ? "spec" : "velocity_vector_hip_height_path") +
                 ", J = " + std::to_string(r.cost) + ", " + std::to_string(r.evaluations) +
                 " evaluations");
}
BENCHMARK(BM_NelderMeadContinuation)
    ->DenseRange(0, 1)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace gaitlab

namespace gaitlab {
namespace {

// The whole `gaitlab optimize --speed 2.3` search (8 starts on the machine's
// cores) per solver; issue goals: SLSQP under 1 s, Nelder-Mead under 10 s.
// Nelder-Mead runs as experiments/first_step_neldermead.ini does (exact
// penalty, 20 restarts, 100000 evaluations per start), since with the
// 20000-evaluation default it stops infeasible.
void BM_OptimizeFirstStep(benchmark::State& state) {
  const FirstStepProblem problem(FiveLinkModel(), FirstStepDefinition{});
  SolverOptions solver;
  solver.algorithm = static_cast<Algorithm>(state.range(0));
  if (solver.algorithm == Algorithm::nelder_mead) {
    solver.restarts = 20;
    solver.max_evaluations = 100000;
  }
  double cost = 0;
  for (auto _ : state) {
    cost = solve_first_step(problem, solver, MultiStartSettings{}).search.best.cost;
  }
  state.SetLabel(algorithm_name(solver.algorithm) + ", J = " + std::to_string(cost));
}
BENCHMARK(BM_OptimizeFirstStep)
    ->Arg(static_cast<int>(Algorithm::slsqp))
    ->Arg(static_cast<int>(Algorithm::nelder_mead))
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace gaitlab

namespace gaitlab {
namespace {

// Named readings (docs/reproduction.md): one evaluation with gradients, and
// the whole SLSQP search with 8 starts. The continuation's evaluation is two
// segments' worth of nodes; its search is what the reproduction study pays
// per periodic variant.
constexpr const char* kBenchedPresets[] = {"spec", "velocity_vector_hip_height_path", "periodic1",
                                           "periodic3_least_squares", "physiological"};

void BM_PresetEvaluation(benchmark::State& state) {
  const char* name = kBenchedPresets[state.range(0)];
  const FirstStepProblem problem(FiveLinkModel(), problem_preset(name));
  std::vector<double> x = problem.nominal_start();
  NlpEvaluation e;
  for (auto _ : state) {
    x[0] += 1e-12;
    problem.evaluate(x, true, e);
    benchmark::DoNotOptimize(e.cost);
  }
  state.SetLabel(name);
}
BENCHMARK(BM_PresetEvaluation)->DenseRange(0, 4);

// What the stance foot's contact rows cost (issue 29: under 10 % of one
// evaluation): the physiological reading with contact off and on, one
// evaluation with and without gradients at its nominal start.
void BM_ContactEvaluation(benchmark::State& state) {
  FirstStepDefinition d = problem_preset("physiological");
  if (state.range(0) == 0) d.contact.reset();
  const FirstStepProblem problem(FiveLinkModel(), d);
  std::vector<double> x = problem.nominal_start();
  NlpEvaluation e;
  for (auto _ : state) {
    x[0] += 1e-12;
    problem.evaluate(x, state.range(1) != 0, e);
    benchmark::DoNotOptimize(e.cost);
  }
  state.SetLabel(state.range(0) ? "contact rows" : "no contact rows");
}
BENCHMARK(BM_ContactEvaluation)->ArgNames({"contact", "gradients"})->ArgsProduct({{0, 1}, {0, 1}});

void BM_OptimizePreset(benchmark::State& state) {
  const char* name = kBenchedPresets[state.range(0)];
  const FirstStepProblem problem(FiveLinkModel(), problem_preset(name));
  double cost = 0, tf = 0;
  for (auto _ : state) {
    const FirstStepSolution s = solve_first_step(problem, SolverOptions{}, MultiStartSettings{});
    cost = s.search.best.cost;
    tf = s.report.duration;
  }
  state.SetLabel(std::string(name) + ", J = " + std::to_string(cost) +
                 ", tf = " + std::to_string(tf));
}
// 4: the physiological reading (issue: 8 starts in under 2 s), both stages.
BENCHMARK(BM_OptimizePreset)
    ->DenseRange(1, 4)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace gaitlab

namespace gaitlab {
namespace {

// SLSQP from one start on the spec reading (issue 15: median < 0.07 s,
// slowest < 0.2 s over the 8 starts `gaitlab optimize` uses), one start per
// run, on one thread: scripts/bench-goals takes the median and the slowest.
void BM_SlsqpOneStart(benchmark::State& state) {
  const FirstStepProblem problem(FiveLinkModel(), problem_preset("spec"));
  const MultiStartSettings m;
  const std::vector<double> start = perturbed_starts(problem, problem.nominal_start(), m.starts,
                                                     m.spread, m.seed)[state.range(0)];
  SolveResult r;
  for (auto _ : state) r = solve(problem, start, SolverOptions{});
  state.SetLabel("J = " + std::to_string(r.cost) + ", " + std::to_string(r.evaluations) +
                 " evaluations");
}
BENCHMARK(BM_SlsqpOneStart)
    ->ArgName("start")
    ->DenseRange(0, 7)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace gaitlab
