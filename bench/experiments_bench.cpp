// Monte Carlo throughput on the 2.3 m/s first step at rtol 1e-8 (issue
// goal: at least 1000 direct trials per second per core, near-linear on 2
// cores). items_per_second is trials per second at the given thread count.
#include <benchmark/benchmark.h>

#include "bench/spec_plan.hpp"
#include "experiments/study_runner.hpp"

namespace gaitlab {
namespace {

// Arg 0: 0 modeling error with exact torques, 1 white torque noise on 100 Hz
// cubic samples, 2 the inverse side (Butterworth); arg 1: threads.
void BM_StudyTrials(benchmark::State& state) {
  StudyDefinition s;
  s.levels = {0.01};
  s.trials = 200;
  StudyArm arm;
  arm.name = "arm";
  switch (state.range(0)) {
    case 0:
      s.replay.input = ReplayInput::exact;
      arm.direct.model_error = 1;
      break;
    case 1:
      s.replay.input = ReplayInput::sampled;
      arm.direct.torque_noise = 1;
      break;
    default:
      arm.side = StudySide::inverse;
  }
  s.arms = {arm};
  const StudyContext context(FiveLinkModel(), bench::spec_plan(), s);
  RunSettings run;
  run.threads = static_cast<unsigned>(state.range(1));
  for (auto _ : state) benchmark::DoNotOptimize(run_trials(context, run).size());
  state.SetItemsProcessed(state.iterations() * s.trials);
  const char* kinds[] = {"direct, model error, exact torques", "direct, torque noise, 100 Hz cubic",
                         "inverse, butterworth"};
  state.SetLabel(kinds[state.range(0)]);
}
BENCHMARK(BM_StudyTrials)
    ->ArgNames({"kind", "threads"})
    ->ArgsProduct({{0, 1, 2}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace gaitlab
