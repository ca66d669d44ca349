#include "integrators/deviation_ode.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "integrators/simulation.hpp"
#include "model/units.hpp"
#include "support/plans.hpp"

namespace gaitlab {
namespace {

// The reference plan's torques sampled at 100 Hz (cubic), with 1 N m of
// white noise per joint and sample from a fixed seed: a study's noisy trial.
SampledTorques noisy_torques(const FiveLinkModel& model, const PlannedMotion& plan) {
  const PlanTorques exact(model, plan);
  std::vector<double> t;
  std::vector<Vector5> T;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int i = 0; i / 100.0 <= plan.duration(); ++i) {
    t.push_back(i / 100.0);
    Vector5 v = exact.torque(t.back());
    for (Eigen::Index j = 0; j < 5; ++j) v[j] += normal(rng);
    T.push_back(v);
  }
  return SampledTorques(std::move(t), std::move(T), Interpolation::cubic);
}

struct ClosedLoopRun {
  SimulationResult result;
  double max_deviation = 0;  // rad, from the plan
};

ClosedLoopRun run(const FiveLinkModel& model, const PlannedMotion& plan, const TorqueInput& input,
                  bool deviation, double rtol = 1e-9) {
  FeedbackSettings f;
  f.law = FeedbackLaw::pd;
  f.omega = 30;
  FeedbackLoop loop(model, plan, input, f);
  SimulationSettings s;
  s.output_times = equally_spaced(0, input.end_time(), 101);
  s.events.stop_on.clear();
  s.feedback = &loop;
  s.deviation_coordinates = deviation;
  s.integrator.rtol = rtol;
  s.integrator.atol = rtol / 100;
  const KinematicSample start = plan.at(0);
  ClosedLoopRun r{simulate(model, input, start.q, start.qd, s), 0};
  for (const TrajectorySample& x : r.result.trajectory) {
    r.max_deviation = std::max(r.max_deviation, (x.q - plan.at(x.t).q).cwiseAbs().maxCoeff());
  }
  return r;
}

TEST(DeviationOde, ANoisyClosedLoopRunIsTheSameInEitherCoordinates) {
  // Both runs keep each step's error within rtol of the state (the same
  // weights), and the loop contracts what an error leaves: at rtol 1e-9 each
  // is ~2e-10 rad from a 1e-13 run. 1e-8 rad is fifty times that, and a
  // wrong reference r(t) or a z/x mix-up would be off by the plan's motion.
  const FiveLinkModel model;
  const PlannedMotion& plan = test::reference_plan();
  const SampledTorques input = noisy_torques(model, plan);
  const ClosedLoopRun x = run(model, plan, input, false), z = run(model, plan, input, true),
                      tight = run(model, plan, input, true, 1e-13);
  ASSERT_EQ(x.result.status, SimulationStatus::completed);
  ASSERT_EQ(z.result.status, SimulationStatus::completed);
  ASSERT_EQ(x.result.trajectory.size(), z.result.trajectory.size());
  EXPECT_GT(x.max_deviation, radians(0.01));  // the noise does move the walker
  for (std::size_t i = 0; i < x.result.trajectory.size(); ++i) {
    const TrajectorySample &a = x.result.trajectory[i], &b = z.result.trajectory[i],
                           &c = tight.result.trajectory[i];
    ASSERT_EQ(a.t, b.t);
    EXPECT_LT((a.q - c.q).cwiseAbs().maxCoeff(), 1e-8) << "t = " << a.t;
    EXPECT_LT((b.q - c.q).cwiseAbs().maxCoeff(), 1e-8) << "t = " << b.t;
    EXPECT_LT((b.qd - c.qd).cwiseAbs().maxCoeff(), 1e-6) << "t = " << b.t;
    // The recorded torque is the loop's at the recorded state.
    EXPECT_LT((a.torque - b.torque).cwiseAbs().maxCoeff(), 1e-4) << "t = " << a.t;
  }
}

TEST(DeviationOde, AnUnexcitedLoopNeedsFewStepsAlongTheDeviation) {
  // The exact input on the nominal model: the run stays on the plan, so z
  // stays near zero and its derivatives with it, while x carries the plan's
  // motion through a loop of frequency 30 rad/s, whose stage terms an
  // explicit step must resolve (a step count, deterministic, not a time:
  // 289 against 21 steps when this was written).
  const FiveLinkModel model;
  const PlannedMotion& plan = test::reference_plan();
  const PlanTorques input(model, plan);
  const ClosedLoopRun x = run(model, plan, input, false), z = run(model, plan, input, true);
  ASSERT_EQ(z.result.status, SimulationStatus::completed);
  EXPECT_LT(z.result.stats.steps * 4, x.result.stats.steps);
  EXPECT_LT(z.max_deviation, radians(1e-6));
}

TEST(DeviationOde, WeighsTheErrorByTheStateItStandsFor) {
  const FiveLinkModel model;
  const PlannedMotion& plan = test::reference_plan();
  const PlanTorques input(model, plan);
  FeedbackSettings f;
  f.law = FeedbackLaw::pd;
  FeedbackLoop loop(model, plan, input, f);
  WalkerOde walker(model, input, EventSettings{}, &loop);
  DeviationOde ode(walker, loop);
  const double t = 0.3;
  std::array<double, 10> z{}, zdot{}, w{}, x{};
  z[2] = 0.01;
  ode.rhs(t, z.data(), zdot.data());  // the weights' time is the last right-hand side's
  ode.error_weights(z.data(), 1e-6, 1e-9, w.data());
  ode.to_state(t, z.data(), x.data());
  const KinematicSample p = plan.at(t);
  for (int i = 0; i < 10; ++i) {
    const double reference = i < 5 ? p.q[i] : p.qd[i - 5];
    EXPECT_DOUBLE_EQ(x[i], reference + z[i]);
    EXPECT_DOUBLE_EQ(w[i], 1 / (1e-6 * std::abs(x[i]) + 1e-9));
  }
  std::array<double, 10> back{};
  ode.to_deviation(t, x.data(), back.data());
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(back[i], z[i], 1e-15);
}

}  // namespace
}  // namespace gaitlab
