// Closed-loop trials against open-loop ones (issue: at most 1.5x), on the
// default plan at the torque study's settings (100 Hz cubic samples, 1 %
// white torque noise, ERK Fehlberg 7(8) at rtol 1e-9): one trial per
// iteration, the trial index cycling so that every iteration is a new trial.
#include <benchmark/benchmark.h>

#include "bench/spec_plan.hpp"
#include "experiments/trial.hpp"

namespace gaitlab {
namespace {

// Arg 0: 0 open loop, 1 pd (omega 30), 2 computed torque (omega 30), 3
// computed torque with a 50 ms delay (omega 10, its history read between
// step ends). Arg 1: the loop's tolerance factor (1: the open loop's rtol; 100:
// its accuracy, docs/feedback.md).
StudyDefinition noise_study(int loop, double tolerance_factor) {
  StudyDefinition s;
  s.levels = {0.01};
  s.trials = 1000;
  s.replay.input = ReplayInput::sampled;
  StudyArm arm;
  arm.name = "noise";
  arm.direct.torque_noise = 1;
  FeedbackSettings& f = arm.direct.feedback;
  if (loop == 1) f.law = FeedbackLaw::pd;
  if (loop >= 2) f.law = FeedbackLaw::computed_torque;
  f.omega = loop == 3 ? 10 : 30;
  if (loop == 3) f.delay = 0.05;
  f.tolerance_factor = tolerance_factor;
  s.arms = {arm};
  return s;
}

void BM_DirectTrial(benchmark::State& state) {
  const int loop = static_cast<int>(state.range(0));
  const auto factor = static_cast<double>(state.range(1));
  const StudyContext context(FiveLinkModel(), bench::default_plan(), noise_study(loop, factor));
  int trial = 0;
  double steps = 0;
  for (auto _ : state) {
    const TrialRecord r = context.run(0, 0, trial++ % 1000);
    steps += *r.steps;
    benchmark::DoNotOptimize(r.max_deviation);
  }
  state.counters["steps"] = benchmark::Counter(steps / static_cast<double>(state.iterations()));
  const char* labels[] = {"open loop", "pd, omega 30", "computed torque, omega 30",
                          "computed torque, omega 10, delay 50 ms"};
  state.SetLabel(std::string(labels[loop]) +
                 (loop > 0 ? ", loop tolerance x" + std::to_string(state.range(1)) : ""));
}
BENCHMARK(BM_DirectTrial)
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({3, 1})
    ->Args({1, 100})
    ->Args({2, 100})
    ->Args({3, 100})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace
}  // namespace gaitlab
