// Per-call cost of the model's dynamics (issue goal: inverse < 100 ns,
// forward < 200 ns on the lab's 2-core machine).
#include <benchmark/benchmark.h>

#include "model/dynamics.hpp"
#include "model/kinematics.hpp"
#include "trajectory/sample_motion.hpp"

namespace gaitlab {
namespace {

// States from the sample motion, cycled, so branch predictors and caches see
// varied but realistic inputs.
const Kinematics& states() {
  static const Kinematics k = sample_motion({});
  return k;
}

void BM_InverseDynamics(benchmark::State& state) {
  const FiveLinkModel model;
  const Kinematics& k = states();
  std::size_t i = 0;
  for (auto _ : state) {
    const KinematicSample& s = k[i++ % k.size()];
    benchmark::DoNotOptimize(inverse_dynamics(model, s.q, s.qd, s.qdd));
  }
}
BENCHMARK(BM_InverseDynamics);

void BM_ForwardDynamics(benchmark::State& state) {
  const FiveLinkModel model;
  const Kinematics& k = states();
  std::vector<Vector5> torques;
  for (const KinematicSample& s : k) torques.push_back(inverse_dynamics(model, s.q, s.qd, s.qdd));
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t n = i++ % k.size();
    benchmark::DoNotOptimize(forward_dynamics(model, k[n].q, k[n].qd, torques[n]));
  }
}
BENCHMARK(BM_ForwardDynamics);

void BM_MassMatrix(benchmark::State& state) {
  const FiveLinkModel model;
  const Kinematics& k = states();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(mass_matrix(model, k[i++ % k.size()].q));
}
BENCHMARK(BM_MassMatrix);

void BM_LandmarkPositions(benchmark::State& state) {
  const FiveLinkModel model;
  const Kinematics& k = states();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(landmark_positions(model, k[i++ % k.size()].q));
}
BENCHMARK(BM_LandmarkPositions);

}  // namespace
}  // namespace gaitlab
