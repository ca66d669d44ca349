// Cost of one evaluation of the paper's first-step NLP (issue goal: cost plus
// constraints under 20 us at N = 100, K = 2), with and without gradients.
#include <benchmark/benchmark.h>

#include "optim/first_step_problem.hpp"

namespace gaitlab {
namespace {

void BM_FirstStepEvaluation(benchmark::State& state) {
  FirstStepDefinition d;
  d.intervals = static_cast<int>(state.range(0));
  const FirstStepProblem problem(FiveLinkModel(), d);
  std::vector<double> x = problem.nominal_start();
  NlpEvaluation e;
  const bool gradients = state.range(1) != 0;
  for (auto _ : state) {
    x[0] += 1e-12;  // a new point each time, as an optimizer gives
    problem.evaluate(x, gradients, e);
    benchmark::DoNotOptimize(e.cost);
  }
}
BENCHMARK(BM_FirstStepEvaluation)->ArgNames({"N", "gradients"})->Args({100, 0})->Args({100, 1});

}  // namespace
}  // namespace gaitlab
