#include "integrators/replay.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "optim/first_step_problem.hpp"

namespace gaitlab {
namespace {

// A plan of the paper's form without solving: the first-step problem's
// nominal start (a rough step), quick to build.
PlannedMotion rough_plan() {
  const FirstStepProblem problem(FiveLinkModel(), FirstStepDefinition{});
  return problem.motion(problem.nominal_start());
}

TEST(Replay, ExactTorquesFollowThePlanAtFirst) {
  // At rtol 1e-10 the state error starts near 1e-10 and grows ~e^(25 t):
  // after 0.1 s still below 1e-7 rad.
  ReplaySettings s;
  s.cvode.rtol = 1e-10;
  s.cvode.atol = 1e-12;
  s.events.stop_on.clear();
  const ReplayResult r = replay(FiveLinkModel(), rough_plan(), s);
  ASSERT_FALSE(r.deviation.t.empty());
  for (std::size_t i = 0; i < r.deviation.t.size() && r.deviation.t[i] <= 0.1; ++i) {
    EXPECT_LT(r.deviation.angle[i].cwiseAbs().maxCoeff(), 1e-7) << "t = " << r.deviation.t[i];
    EXPECT_LT(r.deviation.swing_ankle[i].norm(), 1e-7);
  }
  EXPECT_EQ(r.simulation.events.back().kind, EventKind::touchdown);
  EXPECT_EQ(r.deviation.t.size(), 201u);
}

TEST(Replay, SampledTorquesDriftSoonerThanExactOnes) {
  // A zero-order hold at 100 Hz delays the torques by 5 ms on average: an
  // input error far above the integrator's, so 1 deg is passed sooner.
  ReplaySettings exact;
  exact.events.stop_on.clear();
  ReplaySettings held = exact;
  held.input = ReplayInput::sampled;
  held.interpolation = Interpolation::zero_order_hold;
  const PlannedMotion plan = rough_plan();
  const ReplayResult a = replay(FiveLinkModel(), plan, exact);
  const ReplayResult b = replay(FiveLinkModel(), plan, held);
  ASSERT_TRUE(b.first_exceeds[0].has_value());
  EXPECT_LT(*b.first_exceeds[0], a.first_exceeds[0].value_or(plan.duration() + 1));
}

TEST(Replay, FirstExceedTimesLieBetweenTheSamplesAroundTheCrossing) {
  ReplaySettings s;  // held torques, which drift past 1 deg (above)
  s.events.stop_on.clear();
  s.input = ReplayInput::sampled;
  s.interpolation = Interpolation::zero_order_hold;
  const ReplayResult r = replay(FiveLinkModel(), rough_plan(), s);
  const double limit = 1.0 * std::numbers::pi / 180;
  ASSERT_TRUE(r.first_exceeds[0].has_value());
  const double t = *r.first_exceeds[0];
  for (std::size_t i = 0; i < r.deviation.t.size(); ++i) {
    const double worst = r.deviation.angle[i].cwiseAbs().maxCoeff();
    if (r.deviation.t[i] < t) {
      EXPECT_LE(worst, limit) << r.deviation.t[i];
    }
  }
  // Thresholds are passed in order.
  if (r.first_exceeds[1]) {
    EXPECT_GE(*r.first_exceeds[1], t);
  }
}

TEST(Replay, DeviationOfThePlanFromItselfIsZero) {
  const FiveLinkModel model;
  const PlannedMotion plan = rough_plan();
  const Trajectory same = with_inverse_dynamics_torques(model, plan.sample(11));
  const ReplayDeviation d = deviation_from_plan(model, model, plan, same);
  for (std::size_t i = 0; i < d.t.size(); ++i) {
    EXPECT_EQ(d.angle[i].cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(d.hip[i].norm(), 0.0);
  }
}

}  // namespace
}  // namespace gaitlab
