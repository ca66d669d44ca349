// The linear theory against the Monte Carlo it predicts, on the default
// plan at the torque-noise study's settings (100 Hz cubic samples, ERK
// Fehlberg 7(8) at rtol 1e-9 for the measured side): one CVODES run of the
// 10 + 31 sensitivities, the whole linear prediction of one direct arm
// (sensitivities, the noise's propagation, the unperturbed replay and the
// draws), and 100 Monte Carlo trials of the same arm.
#include <benchmark/benchmark.h>

#include "bench/spec_plan.hpp"
#include "experiments/linear_prediction.hpp"
#include "experiments/study_runner.hpp"

namespace gaitlab {
namespace {

StudyDefinition torque_study(int kind, int trials) {
  StudyDefinition s;
  s.levels = {0.001};
  s.trials = trials;
  s.replay.input = ReplayInput::sampled;
  StudyArm arm;
  arm.name = "arm";
  if (kind == 0) arm.direct.torque_noise = 1;
  if (kind == 1) arm.direct.torque_bias = 1;
  s.arms = {arm};
  return s;
}

void BM_ForwardSensitivities(benchmark::State& state) {
  const FiveLinkModel model;
  const PlannedMotion& plan = bench::default_plan();
  const PlanTorques input(model, plan);
  const KinematicSample start = plan.at(0.0);
  SensitivitySettings s;
  s.integrator = LinearSettings{}.integrator;
  s.output_times = equally_spaced(0.0, plan.duration(), 201);
  long steps = 0;
  for (auto _ : state) {
    const SensitivityResult r = forward_sensitivities(model, input, start.q, start.qd, s);
    steps = r.stats.steps;
    benchmark::DoNotOptimize(r.phi.back()(0, 0));
  }
  state.SetLabel("41 sensitivities, adams/newton rtol 1e-8, " + std::to_string(steps) + " steps");
}
BENCHMARK(BM_ForwardSensitivities)->Unit(benchmark::kMillisecond)->UseRealTime();

// Arg: 0 white torque noise, 1 torque bias.
void BM_LinearPrediction(benchmark::State& state) {
  const StudyContext context(FiveLinkModel(), bench::default_plan(),
                             torque_study(static_cast<int>(state.range(0)), 1));
  for (auto _ : state) {
    const LinearResponse r = linear_response(context, 0);
    benchmark::DoNotOptimize(predict_deviation(r, 0.001).median_time_to_1deg);
  }
  state.SetLabel(state.range(0) == 0 ? "white torque noise" : "torque bias");
}
BENCHMARK(BM_LinearPrediction)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same arm by Monte Carlo: 100 trials on one thread.
void BM_MonteCarlo100Trials(benchmark::State& state) {
  const StudyContext context(FiveLinkModel(), bench::default_plan(),
                             torque_study(static_cast<int>(state.range(0)), 100));
  RunSettings run;
  run.threads = 1;
  for (auto _ : state) benchmark::DoNotOptimize(run_trials(context, run).size());
  state.SetLabel(state.range(0) == 0 ? "white torque noise" : "torque bias");
}
BENCHMARK(BM_MonteCarlo100Trials)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace gaitlab
