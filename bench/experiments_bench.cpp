// Monte Carlo throughput on the 2.3 m/s first step at the default integrator
// settings (ERK Fehlberg 7(8), rtol 1e-9). items_per_second is trials per
// second at the given thread count. Inverse trials run on the padded record
// (0.3 s before and after the step).
#include <benchmark/benchmark.h>

#include <string>

#include "bench/spec_plan.hpp"
#include "experiments/study_runner.hpp"

namespace gaitlab {
namespace {

// Arg 0: 0 modeling error with exact torques, 1 white torque noise on 100 Hz
// cubic samples, 2 the inverse side with Butterworth, 3 with the quintic
// spline (GCV), 4 with the quintic spline (known variance), 5 the paired
// study's three arms (experiments/paired.ini: kinds 1, 2 and 3 together, 200
// trials each); arg 1: threads.
void BM_StudyTrials(benchmark::State& state) {
  StudyDefinition s;
  s.levels = {0.01};
  s.trials = 200;
  StudyArm arm;
  arm.name = "arm";
  switch (state.range(0)) {
    case 5: {
      s.replay.input = ReplayInput::sampled;
      StudyArm direct = arm, butterworth = arm, spline = arm;
      direct.name = "direct_torque_noise";
      direct.direct.torque_noise = 1;
      butterworth.name = "inverse_butterworth";
      butterworth.side = StudySide::inverse;
      spline.name = "inverse_spline";
      spline.side = StudySide::inverse;
      spline.inverse.method = Differentiation::spline;
      s.arms = {direct, butterworth, spline};
      break;
    }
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
      if (state.range(0) >= 3) arm.inverse.method = Differentiation::spline;
      if (state.range(0) == 4) {
        arm.inverse.settings.spline.criterion = SplineCriterion::known_variance;
      }
  }
  if (s.arms.empty()) s.arms = {arm};
  const StudyContext context(FiveLinkModel(), bench::spec_plan(), s);
  RunSettings run;
  run.threads = static_cast<unsigned>(state.range(1));
  for (auto _ : state) benchmark::DoNotOptimize(run_trials(context, run).size());
  state.SetItemsProcessed(state.iterations() * s.trials * static_cast<std::int64_t>(s.arms.size()));
  const char* kinds[] = {"direct, model error, exact torques",
                         "direct, torque noise, 100 Hz cubic",
                         "inverse, butterworth",
                         "inverse, quintic spline (GCV)",
                         "inverse, quintic spline (known variance)",
                         "paired: torque noise, butterworth, quintic spline (GCV)"};
  state.SetLabel(kinds[state.range(0)]);
}
// What the stance foot's contact events cost a direct trial (issue 29:
// under 5 %): 200 torque-noise trials (1 %, 100 Hz cubic) on one thread,
// the contact roots off and on (the runs stop at a fall either way, so both
// integrate the same steps), on the spec plan (its centre of pressure off
// the sole: events fire often) and on the default plan.
void BM_ContactEventTrials(benchmark::State& state) {
  StudyDefinition s;
  s.levels = {0.01};
  s.trials = 200;
  s.replay.input = ReplayInput::sampled;
  s.replay.events.contact = state.range(0) != 0;
  StudyArm arm;
  arm.name = "arm";
  arm.direct.torque_noise = 1;
  s.arms = {arm};
  const StudyContext context(FiveLinkModel(),
                             state.range(1) ? bench::default_plan() : bench::spec_plan(), s);
  RunSettings run;
  run.threads = 1;
  for (auto _ : state) benchmark::DoNotOptimize(run_trials(context, run).size());
  state.SetItemsProcessed(state.iterations() * s.trials);
  state.SetLabel(std::string(state.range(0) ? "contact events" : "no contact events") +
                 (state.range(1) ? ", default plan" : ", spec plan"));
}
BENCHMARK(BM_ContactEventTrials)
    ->ArgNames({"contact", "default_plan"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(BM_StudyTrials)
    ->ArgNames({"kind", "threads"})
    ->ArgsProduct({{0, 1, 2, 3, 4, 5}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace gaitlab
