// One open-loop replay of the 2.3 m/s first step (issue goal: under 1 ms at
// rtol 1e-8; the right-hand side is one forward-dynamics call), and the
// right-hand side itself.
#include <benchmark/benchmark.h>

#include "bench/spec_plan.hpp"
#include "integrators/replay.hpp"

namespace gaitlab {
namespace {

// Args: method (0 BDF with Newton and the analytic Jacobian, 1 Adams with
// fixed-point iteration, the default), and whether the run stops at the fall
// (the default events) or goes on to the planned touchdown.
void BM_ReplayFirstStep(benchmark::State& state) {
  const FiveLinkModel model;
  ReplaySettings s;
  if (state.range(0) == 0) {
    s.cvode.method = OdeMethod::bdf;
    s.cvode.iteration = NonlinearIteration::newton;
  }
  s.cvode.rtol = 1e-8;
  s.cvode.atol = 1e-10;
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
  state.SetLabel(ode_method_name(s.cvode.method) + ", " + std::to_string(steps) +
                 " steps to t = " + std::to_string(end).substr(0, 5) + " s");
}
BENCHMARK(BM_ReplayFirstStep)
    ->ArgNames({"bdf0_adams1", "stop_at_fall"})
    ->Args({1, 1})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({0, 0})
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
