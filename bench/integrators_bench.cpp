// One open-loop replay of the 2.3 m/s first step with exact torques, by
// each method at the tolerance that keeps its integration error small on
// the default plan (docs/direct.md, "Integrator comparison"), and the
// right-hand side itself.
#include <benchmark/benchmark.h>

#include "bench/spec_plan.hpp"
#include "integrators/replay.hpp"

namespace gaitlab {
namespace {

// Args: method (0 BDF with Newton and the analytic Jacobian at rtol 1e-12,
// 1 Adams with fixed-point iteration at rtol 1e-13, 2 the default: ERK
// Fehlberg 7(8) at rtol 1e-9; atol = rtol/100), and whether the run stops
// at the fall (the default events) or goes on to the planned touchdown.
void BM_ReplayFirstStep(benchmark::State& state) {
  const FiveLinkModel model;
  ReplaySettings s;
  if (state.range(0) == 0) {
    s.integrator.method = OdeMethod::bdf;
    s.integrator.iteration = NonlinearIteration::newton;
    s.integrator.rtol = 1e-12;
    s.integrator.atol = 1e-14;
  } else if (state.range(0) == 1) {
    s.integrator.method = OdeMethod::adams;
    s.integrator.rtol = 1e-13;
    s.integrator.atol = 1e-15;
  }
  if (state.range(1) == 0) s.events.stop_on.clear();
  const PlannedMotion& p = bench::spec_plan();
  long steps = 0;
  double end = 0;
  for (auto _ : state) {
    const ReplayResult r = replay(model, p, s);
    steps = r.simulation.stats.steps;
    end = r.simulation.trajectory.back().t;
    benchmark::DoNotOptimize(r.final_angle_deviation);
  }
  state.SetLabel(integrator_label(s.integrator) + ", " + std::to_string(steps) +
                 " steps to t = " + std::to_string(end).substr(0, 5) + " s");
}
BENCHMARK(BM_ReplayFirstStep)
    ->ArgNames({"bdf0_adams1_erk2", "stop_at_fall"})
    ->ArgsProduct({{2, 1, 0}, {1, 0}})
    ->Unit(benchmark::kMicrosecond);

void BM_WalkerRhs(benchmark::State& state) {
  const FiveLinkModel model;
  const PlanTorques input(model, bench::spec_plan());
  WalkerOde ode(model, input, EventSettings{});
  const KinematicSample s = bench::spec_plan().at(0.5);
  double y[10], ydot[10];
  for (int i = 0; i < 5; ++i) {
    y[i] = s.q(i);
    y[5 + i] = s.qd(i);
  }
  double t = 0.5;
  for (auto _ : state) {
    ode.rhs(t, y, ydot);
    benchmark::DoNotOptimize(ydot[9]);
    t += 1e-9;
  }
}
BENCHMARK(BM_WalkerRhs);

}  // namespace
}  // namespace gaitlab
