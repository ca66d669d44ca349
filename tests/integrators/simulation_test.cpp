#include "integrators/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "model/ground_reaction.hpp"
#include "model/kinematics.hpp"
#include "support/compare.hpp"
#include "support/motion_torques.hpp"

namespace gaitlab {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

class ConstantTorques final : public TorqueInput {
 public:
  ConstantTorques(Vector5 T, double end) : T_(T), end_(end) {}
  Vector5 torque(double) const override { return T_; }
  double start_time() const override { return 0; }
  double end_time() const override { return end_; }

 private:
  Vector5 T_;
  double end_;
};

SimulationSettings settings(double end, double rtol, int points = 51) {
  SimulationSettings s;
  s.integrator.rtol = rtol;
  s.integrator.atol = rtol * 1e-2;
  s.events.stop_on.clear();
  s.output_times = equally_spaced(0.0, end, points);
  return s;
}

double energy(const FiveLinkModel& m, const TrajectorySample& s) {
  return kinetic_energy(m, s.q, s.qd) + potential_energy(m, s.q);
}

TEST(Simulation, EnergyIsConservedWithoutTorquesAndTheDriftShrinksWithRtol) {
  // Zero torque: a conservative system, released from a slightly perturbed
  // upright pose (it falls). Energy is constant along every exact
  // trajectory, so the instability does not amplify an energy error: the
  // drift is at most the sum of the steps' own. A step's local error is
  // within rtol |y| + atol in the weighted RMS norm, so at most sqrt(10)
  // times that in any component: ~5 rtol rad on angles of ~1.6 rad. The
  // potential energy moves by about M g L ~ 80 * 9.81 * 0.95 ~ 750 J per
  // rad, the kinetic energy far less at these rates (a few rad/s, inertias
  // of a few kg m^2), so each step adds at most ~4e3 J * rtol. The bound is
  // that times the run's steps; and the drift falls with rtol (by more than
  // two of the four orders, as the step sequence changes with rtol too).
  const FiveLinkModel model;
  const ConstantTorques zero(Vector5::Zero(), 0.5);
  const Vector5 q0 = Vector5::Constant(std::numbers::pi / 2) +
                     (Vector5() << 0.02, -0.01, 0.03, -0.02, 0.01).finished();
  for (OdeMethod method : {OdeMethod::erk, OdeMethod::adams, OdeMethod::bdf}) {
    double drift[2];
    int k = 0;
    for (double rtol : {1e-6, 1e-10}) {
      SimulationSettings s = settings(0.5, rtol);
      s.integrator.method = method;
      if (method == OdeMethod::bdf) s.integrator.iteration = NonlinearIteration::newton;
      const SimulationResult r = simulate(model, zero, q0, Vector5::Zero(), s);
      ASSERT_EQ(r.status, SimulationStatus::completed) << r.message;
      const double e0 = energy(model, r.trajectory.front());
      drift[k] = 0;
      for (const TrajectorySample& x : r.trajectory)
        drift[k] = std::max(drift[k], std::abs(energy(model, x) - e0));
      EXPECT_LT(drift[k], 4e3 * rtol * static_cast<double>(r.stats.steps))
          << ode_method_name(method) << ", rtol " << rtol;
      // The motion is not trivial: the model has fallen a good way.
      EXPECT_GT(std::abs(r.trajectory.back().q(kLink1) - q0(kLink1)), 0.1);
      ++k;
    }
    EXPECT_LT(drift[1], drift[0] * 1e-2) << ode_method_name(method);
  }
}

TEST(Simulation, ConstantTorquesDoTheWorkThatChangesTheEnergy) {
  // With constant T the actuators' work is T . (phi(t) - phi(0)), phi the
  // joint angles the actuators turn (actuator_rates of the angle change).
  const FiveLinkModel model;
  const Vector5 T = (Vector5() << 30, -20, 15, 5, 40).finished();
  const ConstantTorques input(T, 0.4);
  const Vector5 q0 = Vector5::Constant(std::numbers::pi / 2);
  const SimulationResult r = simulate(model, input, q0, Vector5::Zero(), settings(0.4, 1e-10));
  ASSERT_EQ(r.status, SimulationStatus::completed);
  const double e0 = energy(model, r.trajectory.front());
  for (const TrajectorySample& s : r.trajectory) {
    const double work = T.dot(actuator_rates(s.q - q0));
    EXPECT_NEAR(energy(model, s) - e0, work, 1e-5) << "t = " << s.t;
  }
}

TEST(Simulation, InverseDynamicsTorquesReproduceTheMotionMoreCloselyAtTighterRtol) {
  // The open-loop model amplifies errors at growth rates near 20-30 1/s
  // around upright. Over 0.25 s that is e^(25 * 0.25) ~ 500, so an error of
  // size rtol at each step ends near 1e3 rtol: at rtol 1e-10 the motion is
  // followed to 1e-6 rad, and tightening rtol from 1e-6 to 1e-10 shrinks the
  // error by over two orders.
  const FiveLinkModel model;
  const test::MotionTorques input(model, SampleMotion{}, 0.25);
  const KinematicSample start = sample_motion_at(SampleMotion{}, 0.0);
  double error[2];
  int k = 0;
  for (double rtol : {1e-6, 1e-10}) {
    const SimulationResult r = simulate(model, input, start.q, start.qd, settings(0.25, rtol));
    ASSERT_EQ(r.status, SimulationStatus::completed);
    error[k] = 0;
    for (const TrajectorySample& s : r.trajectory) {
      error[k] =
          std::max(error[k], (s.q - sample_motion_at(SampleMotion{}, s.t).q).cwiseAbs().maxCoeff());
    }
    ++k;
  }
  EXPECT_LT(error[1], 1e-6);
  EXPECT_LT(error[1], error[0] * 1e-2);
}

TEST(Simulation, BdfAndAdamsAgree) {
  const FiveLinkModel model;
  const test::MotionTorques input(model, SampleMotion{}, 0.25);
  const KinematicSample start = sample_motion_at(SampleMotion{}, 0.0);
  SimulationSettings bdf = settings(0.25, 1e-10), adams = bdf;
  bdf.integrator.method = OdeMethod::bdf;
  bdf.integrator.iteration = NonlinearIteration::newton;
  adams.integrator.method = OdeMethod::adams;
  const SimulationResult a = simulate(model, input, start.q, start.qd, bdf);
  const SimulationResult b = simulate(model, input, start.q, start.qd, adams);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  // Both within 1e-6 rad of the motion (test above), so within 2e-6 of each other.
  EXPECT_TRUE(test::matrices_near(a.trajectory.back().q, b.trajectory.back().q, 2e-6));
  EXPECT_GT(a.stats.jacobian_evaluations, 0);
  EXPECT_EQ(b.stats.jacobian_evaluations, 0);
}

// The first time after 0 where g(t) falls through zero, by scanning and
// bisection on the analytic motion.
double first_fall_through_zero(const std::function<double(double)>& g, double end) {
  double a = 1e-6;
  for (double b = a + 1e-3; b <= end; a = b, b += 1e-3) {
    if (g(a) > 0 && g(b) <= 0) {
      for (int i = 0; i < 60; ++i) {
        const double m = 0.5 * (a + b);
        (g(m) > 0 ? a : b) = m;
      }
      return 0.5 * (a + b);
    }
  }
  return -1;
}

struct EventCase {
  EventKind kind;
  SampleMotion motion;
  EventSettings events;
  std::function<double(const FiveLinkModel&, const KinematicSample&)>
      margin;  // > 0 before the event
};

TEST(Simulation, EachEventFiresWhenTheMotionCrossesItsThreshold) {
  // The model follows an analytic motion (inverse-dynamics torques, rtol
  // 1e-10: state error < 1e-6, see above); each event must fire where the
  // analytic motion crosses its threshold. The time error is the state
  // error over the crossing rate (rates here ~ 1-10 per s): < 1e-5 s.
  const FiveLinkModel model;
  std::vector<EventCase> cases;
  {
    EventCase c{EventKind::stance_knee_hyperextension, {}, {}, nullptr};
    c.motion.amplitude << 25 * kDeg, 20 * kDeg, 30 * kDeg, 40 * kDeg, 15 * kDeg;
    c.motion.phase << 0, std::numbers::pi, 0, std::numbers::pi, std::numbers::pi;
    c.events.hyperextension = 5 * kDeg;
    c.margin = [&](const FiveLinkModel&, const KinematicSample& s) {
      return s.q(kLink2) - s.q(kLink1) + 5 * kDeg;
    };
    cases.push_back(c);
    c.kind = EventKind::trunk_tilt;
    c.events = {};
    c.events.hyperextension = 90 * kDeg;  // out of the way
    c.margin = [](const FiveLinkModel&, const KinematicSample& s) {
      return s.q(kLink6) - (std::numbers::pi / 2 - 10 * kDeg);
    };
    cases.push_back(c);
    c.kind = EventKind::fall;
    c.events.trunk_tilt = 90 * kDeg;
    c.events.fall_height = 0.9;
    c.margin = [](const FiveLinkModel& m, const KinematicSample& s) {
      return landmark_positions(m, s.q).hip.y() - 0.9;
    };
    cases.push_back(c);
  }
  {
    // The stance leg folds while the swing leg stays vertical: the swing foot
    // is pushed into the ground (a leg "dropped" by the stance knee).
    EventCase c{EventKind::ankle_scuff, {}, {}, nullptr};
    c.motion.amplitude << 20 * kDeg, -20 * kDeg, 0, 0, 0;
    c.motion.phase << 0, 0, 0, 0, 0;
    c.events.hyperextension = 90 * kDeg;
    c.events.scuff_depth = 0.01;
    c.margin = [](const FiveLinkModel& m, const KinematicSample& s) {
      return landmark_positions(m, s.q).swing_ankle.y() + 0.01;
    };
    cases.push_back(c);
  }
  {
    // The stance foot's contact (model/ground_reaction.hpp): the whole body
    // leans forward (the centre of pressure runs past the toe: heel rise) or
    // back (behind the heel: toe lift); fast swings need more friction than
    // mu and, thrown upward, less than no load (slip, lift-off). Each margin
    // is its root function along the analytic motion, with T1 its inverse
    // dynamics; the posture's events are put out of the way.
    const ModelParameters& p = model.parameters();
    const auto load = [](const FiveLinkModel& m, const KinematicSample& s) {
      return stance_foot_load(m, s.q, s.qd, s.qdd);
    };
    EventCase c{EventKind::heel_rise, {}, {}, nullptr};
    c.events.hyperextension = 90 * kDeg;
    c.events.trunk_tilt = 90 * kDeg;
    c.events.fall_height = 0;
    c.events.scuff_depth = 1;
    const EventSettings out_of_the_way = c.events;
    c.motion.amplitude << -25 * kDeg, -25 * kDeg, -25 * kDeg, -25 * kDeg, 0;
    c.motion.phase.setZero();
    c.margin = [&](const FiveLinkModel& m, const KinematicSample& s) {
      const FootLoad f = load(m, s);
      return (p.L0 + 0.01) * f.force.y() - f.ankle_torque;
    };
    cases.push_back(c);
    c.kind = EventKind::toe_lift;
    c.motion.amplitude *= -1;
    c.margin = [&](const FiveLinkModel& m, const KinematicSample& s) {
      const FootLoad f = load(m, s);
      return f.ankle_torque + (p.heel0 + 0.01) * f.force.y();
    };
    cases.push_back(c);
    c.kind = EventKind::slip;
    c.motion.amplitude << 10 * kDeg, 10 * kDeg, 10 * kDeg, 10 * kDeg, 0;
    c.motion.period = 0.5;
    c.margin = [&](const FiveLinkModel& m, const KinematicSample& s) {
      const FootLoad f = load(m, s);
      return (p.mu + 0.05) * f.force.y() - std::abs(f.force.x());
    };
    cases.push_back(c);
    c.kind = EventKind::lift_off;
    c.events = out_of_the_way;
    c.motion.amplitude << 40 * kDeg, -40 * kDeg, 40 * kDeg, -40 * kDeg, 0;
    c.motion.phase.setZero();
    c.margin = [&](const FiveLinkModel& m, const KinematicSample& s) {
      return load(m, s).force.y();
    };
    cases.push_back(c);
  }
  for (EventCase& c : cases) {
    c.events.stop_on = {c.kind};
    const test::MotionTorques input(model, c.motion, 0.25);
    SimulationSettings s = settings(0.25, 1e-10);
    s.events = c.events;
    const KinematicSample start = sample_motion_at(c.motion, 0.0);
    const SimulationResult r = simulate(model, input, start.q, start.qd, s);
    const double expected = first_fall_through_zero(
        [&](double t) { return c.margin(model, sample_motion_at(c.motion, t)); }, 0.25);
    ASSERT_GT(expected, 0) << event_name(c.kind) << ": the constructed motion must cross";
    ASSERT_EQ(r.status, SimulationStatus::stopped_by_event) << event_name(c.kind);
    ASSERT_FALSE(r.events.empty());
    EXPECT_EQ(r.events.back().kind, c.kind);
    EXPECT_NEAR(r.events.back().t, expected, 1e-5) << event_name(c.kind);
    EXPECT_EQ(r.trajectory.back().t, r.events.back().t);  // the run ends at the event
  }
}

TEST(Simulation, PlannedTouchdownIsRecordedAtTheEnd) {
  const FiveLinkModel model;
  const test::MotionTorques input(model, SampleMotion{}, 0.2);
  SimulationSettings s = settings(0.2, 1e-8);
  s.planned_touchdown = true;
  s.events.hyperextension = 90 * kDeg;
  s.events.trunk_tilt = 90 * kDeg;
  s.events.fall_height = 0;
  s.events.scuff_depth = 1;
  s.events.contact = false;  // the sample motion's centre of pressure leaves the foot
  const KinematicSample start = sample_motion_at(SampleMotion{}, 0.0);
  const SimulationResult r = simulate(model, input, start.q, start.qd, s);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].kind, EventKind::touchdown);
  EXPECT_EQ(r.events[0].t, 0.2);
  EXPECT_EQ(r.trajectory.size(), 51u);
}

// A swing foot that reaches the ground within the window before a planned
// touchdown ends the step early (its own outcome, the end of the run); the
// same scuff earlier in the step is a scuff, and the run goes on.
TEST(Simulation, AScuffJustBeforeAPlannedTouchdownIsAnEarlyTouchdown) {
  const FiveLinkModel model;
  SampleMotion motion;  // the stance leg folds, the swing leg stays vertical
  motion.amplitude << 20 * kDeg, -20 * kDeg, 0, 0, 0;
  motion.phase.setZero();
  const double depth = 0.01;
  const double scuff = first_fall_through_zero(
      [&](double t) {
        return landmark_positions(model, sample_motion_at(motion, t).q).swing_ankle.y() + depth;
      },
      0.5);
  ASSERT_GT(scuff, 0);
  const test::MotionTorques input(model, motion, 0.5);
  const KinematicSample start = sample_motion_at(motion, 0.0);
  const auto run = [&](double end) {
    SimulationSettings s = settings(end, 1e-10);
    s.planned_touchdown = true;
    s.events.hyperextension = 90 * kDeg;
    s.events.contact = false;
    s.events.scuff_depth = depth;
    return simulate(model, input, start.q, start.qd, s);
  };
  const double window = EventSettings{}.early_touchdown_window;
  const SimulationResult early = run(scuff / (1 - window / 2));  // inside the window
  ASSERT_EQ(early.events.size(), 1u);
  EXPECT_EQ(early.events[0].kind, EventKind::early_touchdown);
  EXPECT_NEAR(early.events[0].t, scuff, 1e-5);  // as the other events (above)
  EXPECT_EQ(early.status, SimulationStatus::stopped_by_event);
  EXPECT_EQ(early.trajectory.back().t, early.events[0].t);
  const SimulationResult scuffed = run(scuff / (1 - 2 * window));  // before it
  ASSERT_GE(scuffed.events.size(), 2u);
  EXPECT_EQ(scuffed.events[0].kind, EventKind::ankle_scuff);
  EXPECT_EQ(scuffed.events.back().kind, EventKind::touchdown);
  EXPECT_EQ(scuffed.status, SimulationStatus::completed);
}

TEST(Simulation, ACvodeFailureEndsTheRunWithItsReason) {
  const FiveLinkModel model;
  const ConstantTorques zero(Vector5::Zero(), 1.0);
  SimulationSettings s = settings(1.0, 1e-8);
  s.integrator.max_steps = 2;
  s.output_times = {0.0, 1.0};
  const SimulationResult r = simulate(model, zero, Vector5::Constant(1.5), Vector5::Zero(), s);
  EXPECT_EQ(r.status, SimulationStatus::integrator_failure);
  EXPECT_NE(r.message.find("CV_TOO_MUCH_WORK"), std::string::npos) << r.message;
  EXPECT_LT(r.trajectory.back().t, 1.0);
}

TEST(Simulation, RefusesOutputTimesOutsideTheInput) {
  const FiveLinkModel model;
  const ConstantTorques zero(Vector5::Zero(), 1.0);
  SimulationSettings s = settings(2.0, 1e-8);
  EXPECT_THROW(simulate(model, zero, Vector5::Constant(1.5), Vector5::Zero(), s),
               std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab
