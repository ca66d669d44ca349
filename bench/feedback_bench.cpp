// Closed-loop trials against open-loop ones (issue: at most 1.5x), on the
// default plan at the torque study's settings (100 Hz cubic samples, 1 %
// white torque noise, ERK Fehlberg 7(8) at rtol 1e-9): one trial per
// iteration, the trial index cycling so that every iteration is a new trial.
// And the shipped gain scan, experiments/feedback.ini (issue: 200 trials per
// point in under 2 minutes on 2 cores).
#include <benchmark/benchmark.h>

#include "bench/spec_plan.hpp"
#include "experiments/gain_scan.hpp"
#include "experiments/trial.hpp"
#include "options/study_file.hpp"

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

// Arg 0: trials per point; arg 1: threads. The file's study on the default
// plan (the file names results/first_step, which make demo writes from the
// same problem).
void BM_GainScan(benchmark::State& state) {
  StudyOverrides overrides;
  overrides.trials = static_cast<int>(state.range(0));
  const GainScanFile file = load_gain_scan_file(
      std::filesystem::path(GAITLAB_SOURCE_DIR) / "experiments/feedback.ini", overrides);
  RunSettings run;
  run.threads = static_cast<unsigned>(state.range(1));
  const PlannedMotion& plan = bench::default_plan();
  std::size_t trials = 0, points = 0;
  for (auto _ : state) {
    const GainScanResult r = run_gain_scan(FiveLinkModel(), plan, file.study.study, file.scan, run);
    trials += r.trials_run;
    points += r.points.size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(trials));
  state.counters["points"] =
      benchmark::Counter(static_cast<double>(points) / static_cast<double>(state.iterations()));
  state.SetLabel("experiments/feedback.ini");
}
BENCHMARK(BM_GainScan)
    ->ArgNames({"trials", "threads"})
    ->Args({200, 2})
    ->Iterations(1)
    ->Repetitions(1)  // 47 s here; make bench's five repetitions would take four minutes
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace gaitlab
