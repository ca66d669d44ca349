#include "integrators/feedback.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "integrators/replay.hpp"
#include "model/dynamics.hpp"
#include "model/units.hpp"
#include "support/plans.hpp"

namespace gaitlab {
namespace {

// The plan's exact torques plus a constant bias.
class BiasedTorques final : public TorqueInput {
 public:
  BiasedTorques(const TorqueInput& base, Vector5 bias) : base_(base), bias_(bias) {}
  Vector5 torque(double t) const override { return base_.torque(t) + bias_; }
  double start_time() const override { return base_.start_time(); }
  double end_time() const override { return base_.end_time(); }

 private:
  const TorqueInput& base_;
  Vector5 bias_;
};

ReplaySettings closed_loop(FeedbackLaw law, double omega, double zeta = 1) {
  ReplaySettings s;
  s.events.stop_on.clear();
  s.feedback.law = law;
  s.feedback.omega = omega;
  s.feedback.zeta = zeta;
  return s;
}

TEST(Feedback, WithoutPerturbationTheLoopDoesNotMoveTheReplay) {
  // The exact input on the nominal model: the open loop's deviation is its
  // integration error alone (~1e-3 deg at rtol 1e-9, amplified by the
  // instability). Feedback corrects that error as it arises, so the closed
  // loop may only stay at or below it, and its torque stays a trace.
  const FiveLinkModel model;
  const PlannedMotion& plan = test::reference_plan();
  ReplaySettings open;
  open.events.stop_on.clear();
  const ReplayResult o = replay(model, plan, open);
  for (FeedbackLaw law : {FeedbackLaw::pd, FeedbackLaw::computed_torque}) {
    const ReplayResult c = replay(model, plan, closed_loop(law, 10));
    ASSERT_EQ(c.simulation.status, SimulationStatus::completed) << feedback_law_name(law);
    EXPECT_LE(c.max_angle_deviation, o.max_angle_deviation) << feedback_law_name(law);
    ASSERT_TRUE(c.feedback);
    EXPECT_LT(c.feedback->torque_share, 1e-6) << feedback_law_name(law);
    EXPECT_FALSE(c.feedback->saturated());
  }
  EXPECT_FALSE(o.feedback);
}

// A computed-torque loop with the exact model and no delay makes every
// coordinate's error e = q_plan - q obey e'' + 2 zeta w e' + w^2 e = f
// exactly (not only to first order), with f = -M(q)^-1 B b for a torque bias
// b: T = T_plan + b + ID(q, qd, qdd_p + v) - ID(q_p, qd_p, qdd_p) gives
// M qdd + h = B b + M (qdd_p + v) + h.
TEST(Feedback, ComputedTorqueDecaysAnInitialErrorAsTheGainsSet) {
  const FiveLinkModel model;
  const PlannedMotion& plan = test::reference_plan();
  const PlanTorques input(model, plan);
  const KinematicSample start = plan.at(0.0);
  const double delta = 0.02, w = 12;  // rad (1.1 deg), rad/s
  for (double zeta : {1.0, 0.5}) {
    ReplaySettings s = closed_loop(FeedbackLaw::computed_torque, w, zeta);
    const ReplayResult r = replay(
        ReplayCase{model, model, input, start.q + Vector5::Constant(delta), start.qd}, plan, s);
    ASSERT_EQ(r.simulation.status, SimulationStatus::completed);
    double worst = 0;
    for (std::size_t i = 0; i < r.deviation.t.size(); ++i) {
      const double t = r.deviation.t[i];
      double expected;  // q - q_plan, from q - q_plan = delta at rest
      if (zeta == 1.0) {
        expected = delta * (1 + w * t) * std::exp(-w * t);
      } else {
        const double wd = w * std::sqrt(1 - zeta * zeta);
        expected = delta * std::exp(-zeta * w * t) *
                   (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
      }
      worst = std::max(worst,
                       (r.deviation.angle[i] - Vector5::Constant(expected)).cwiseAbs().maxCoeff());
    }
    // The loop is stable, so the integration error (rtol 1e-9 of |q| ~ 2)
    // no longer grows: 1e-7 rad is a hundred times its local bound.
    EXPECT_LT(worst, 1e-7) << "zeta " << zeta;
  }
}

TEST(Feedback, ComputedTorqueUnderABiasObeysTheGainsEquation) {
  const FiveLinkModel model;
  const PlannedMotion& plan = test::reference_plan();
  const PlanTorques exact(model, plan);
  Vector5 bias = Vector5::Zero();
  bias[1] = 20;  // N m on the stance knee
  const BiasedTorques input(exact, bias);
  const KinematicSample start = plan.at(0.0);
  const double w = 15, zeta = 0.8;
  const ReplayResult r = replay(ReplayCase{model, model, input, start.q, start.qd}, plan,
                                closed_loop(FeedbackLaw::computed_torque, w, zeta));
  ASSERT_EQ(r.simulation.status, SimulationStatus::completed);
  double worst = 0, scale = 0;
  for (const TrajectorySample& x : r.simulation.trajectory) {
    const KinematicSample p = plan.at(x.t);
    const Vector5 e = p.q - x.q, ed = p.qd - x.qd, edd = p.qdd - x.qdd;
    const Vector5 f = -Eigen::LLT<Matrix5>(mass_matrix(model, x.q)).solve(generalized_forces(bias));
    worst = std::max(worst, (edd + 2 * zeta * w * ed + w * w * e - f).cwiseAbs().maxCoeff());
    scale = std::max(scale, f.cwiseAbs().maxCoeff());
  }
  // qdd at each sample is the forward dynamics at the applied torque, so
  // the equation holds to rounding of its terms (|f| ~ 10 rad/s^2 here).
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(worst, 1e-9 * scale);
}

TEST(Feedback, DelayReadsTheRunsOwnHistory) {
  // Computed torque (w = 20 rad/s) with a 10 ms delay under a 5 N m ankle
  // bias, a loop that holds the walker within a degree: the recorded
  // correction at each output time (every 10 ms) must be the law applied to
  // the trajectory's own sample one delay earlier. The loop reads its
  // history by quintic Hermite interpolation over three step ends (steps
  // no longer than the delay, h <= 10 ms), the integrator stopping at the
  // breaking points t = k d: error 2.1e-4 h^6 |x^(6)|, with x^(6) of the
  // rates ~ w^6 x 0.035 rad ~ 2e6 rad/s^7 (the loop's fastest mode on a 2
  // deg error; the plan's harmonics are slower): ~5e-10 rad/s, times Kd M
  // ~ 2 zeta w M ~ 800 N m s/rad: ~4e-7 N m, 4e-8 of the ~10 N m correction
  // (measured 1.0e-8; 3e-5 without the breaking points). Bound: 1e-6 of it.
  const FiveLinkModel model;
  const PlannedMotion& plan = test::reference_plan();
  const PlanTorques exact(model, plan);
  Vector5 bias = Vector5::Zero();
  bias[0] = 5;
  const BiasedTorques input(exact, bias);
  const KinematicSample start = plan.at(0.0);
  FeedbackSettings fs;
  fs.law = FeedbackLaw::computed_torque;
  fs.omega = 20;
  fs.delay = 0.01;
  FeedbackLoop loop(model, plan, input, fs);
  SimulationSettings sim;
  sim.events.stop_on.clear();
  for (int k = 0; k * 0.01 <= 0.8; ++k) sim.output_times.push_back(k * 0.01);
  sim.feedback = &loop;
  const SimulationResult r = simulate(model, input, start.q, start.qd, sim);
  ASSERT_EQ(r.trajectory.size(), sim.output_times.size());
  ASSERT_EQ(r.feedback_torque.size(), r.trajectory.size());
  double worst = 0, scale = 0, deviation = 0;
  const double w = fs.omega, z = fs.zeta;
  for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
    const TrajectorySample& x = r.trajectory[k == 0 ? 0 : k - 1];  // t - delay, or the start
    const KinematicSample p = plan.at(std::max(0.0, r.trajectory[k].t - fs.delay));
    const Vector5 expected =
        inverse_dynamics(model, x.q, x.qd,
                         p.qdd + 2 * z * w * (p.qd - x.qd) + w * w * (p.q - x.q)) -
        inverse_dynamics(model, p.q, p.qd, p.qdd);
    worst = std::max(worst, (r.feedback_torque[k] - expected).cwiseAbs().maxCoeff());
    scale = std::max(scale, expected.cwiseAbs().maxCoeff());
    deviation = std::max(deviation, (x.q - plan.at(x.t).q).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(deviation, radians(2.0));  // the regime the bound assumes
  EXPECT_GT(scale, 1.0);
  EXPECT_LT(worst, 1e-6 * scale);
}

TEST(Feedback, TorqueLimitHoldsAndIsReported) {
  const FiveLinkModel model;
  const PlannedMotion& plan = test::reference_plan();
  ReplaySettings s = closed_loop(FeedbackLaw::pd, 10);
  s.feedback.torque_limit = 100;  // N m, below the plan's peaks
  const ReplayResult r = replay(model, plan, s);
  for (const TrajectorySample& x : r.simulation.trajectory) {
    EXPECT_LE(x.torque.cwiseAbs().maxCoeff(), 100.0);
  }
  ASSERT_TRUE(r.feedback);
  EXPECT_TRUE(r.feedback->saturated());
}

TEST(Feedback, SensorNoiseComesFromTheSeed) {
  const FiveLinkModel model;
  const PlannedMotion& plan = test::reference_plan();
  ReplaySettings s = closed_loop(FeedbackLaw::pd, 10);
  s.feedback.angle_noise = 1e-3;
  s.feedback.rate_noise = 1e-2;
  const ReplayResult a = replay(model, plan, s), b = replay(model, plan, s);
  s.feedback.seed = 2;
  const ReplayResult c = replay(model, plan, s);
  EXPECT_EQ(a.max_angle_deviation, b.max_angle_deviation);
  EXPECT_NE(a.max_angle_deviation, c.max_angle_deviation);
  EXPECT_GT(a.feedback->torque_share, 1e-4);  // the noise is fed back
}

TEST(Feedback, RefusesBadSettingsAndTheOpenLoopsJacobian) {
  FeedbackSettings s;
  s.delay = -1;
  EXPECT_THROW(validate(s), std::invalid_argument);
  s = {};
  s.omega = std::nan("");
  EXPECT_THROW(validate(s), std::invalid_argument);
  EXPECT_THROW(parse_feedback_law("p"), std::invalid_argument);
  ReplaySettings r = closed_loop(FeedbackLaw::pd, 10);
  r.integrator.method = OdeMethod::bdf;
  r.integrator.iteration = NonlinearIteration::newton;
  EXPECT_THROW(replay(FiveLinkModel(), test::reference_plan(), r), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab

namespace gaitlab {
namespace {

// The largest |q - q_plan| of a replay from the plan's start with `delta` on
// the stance ankle's angle, over [t0, t1].
double deviation_between(const ReplayResult& r, double t0, double t1) {
  double worst = 0;
  for (std::size_t i = 0; i < r.deviation.t.size(); ++i) {
    if (r.deviation.t[i] >= t0 && r.deviation.t[i] <= t1) {
      worst = std::max(worst, r.deviation.angle[i].cwiseAbs().maxCoeff());
    }
  }
  return worst;
}

ReplayResult ankle_error_replay(const ReplaySettings& s, double delta) {
  const FiveLinkModel model;
  const PlannedMotion& plan = test::reference_plan();
  const PlanTorques input(model, plan);
  const KinematicSample start = plan.at(0.0);
  Vector5 q0 = start.q;
  q0[0] += delta;
  return replay(ReplayCase{model, model, input, q0, start.qd}, plan, s);
}

TEST(Feedback, PdOnALinearisedJointDecaysAsItsSecondOrderResponse) {
  // A 1e-5 rad error on the stance ankle (the linear regime) under pd at
  // w = 300 rad/s, zeta = 1: the loop's linear part is e'' + 2 w e' + w^2 e
  // = 0 in every coordinate; what pd leaves out (gravity and the velocity
  // terms' dependence on the error) perturbs it by ~|A_open| / w^2 with
  // |A_open| ~ 30^2 1/s^2 (the open loop's eigenvalues, docs/direct.md):
  // 1 % of the error. So the deviation follows delta (1 + w t) e^-wt within
  // 3 % of delta.
  const double delta = 1e-5, w = 300;
  ReplaySettings s = closed_loop(FeedbackLaw::pd, w);
  s.output_points = 2001;  // 0.43 ms apart: the decay takes ~20 ms
  const ReplayResult r = ankle_error_replay(s, delta);
  double worst = 0;
  for (std::size_t i = 0; i < r.deviation.t.size() && r.deviation.t[i] <= 0.05; ++i) {
    const double t = r.deviation.t[i];
    Vector5 expected = Vector5::Zero();
    expected[0] = delta * (1 + w * t) * std::exp(-w * t);
    worst = std::max(worst, (r.deviation.angle[i] - expected).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 0.03 * delta);
}

TEST(Feedback, ADelayedLoopBeyondItsStabilityLimitIsReportedUnstable) {
  // Computed torque with a delay d makes the error, for large w, obey
  // e''(t) = -w^2 e(t - d) - 2 zeta w e'(t - d), whose characteristic
  // equation l^2 + (2 zeta w l + w^2) e^(-l d) = 0 crosses the imaginary axis
  // at l = i y w with y^4 = 1 + 4 zeta^2 y^2 and w d = atan(2 zeta y) / y:
  // w d = 0.6475 for zeta = 1. At d = 5 ms the limit is w = 129.5 rad/s; what
  // the law leaves out (the walker's own dynamics over the delay) moves it
  // by ~(30 / w)^2 ~ 5 %. So w = 100 (w d = 0.5) must damp a 1e-4 rad error
  // and w = 170 (w d = 0.85) must grow it, and the replay say so.
  const double delta = 1e-4, d = 0.005;
  ReplaySettings s = closed_loop(FeedbackLaw::computed_torque, 100);
  s.feedback.delay = d;
  s.output_points = 1001;
  const ReplayResult stable = ankle_error_replay(s, delta);
  EXPECT_LT(deviation_between(stable, 0.15, 0.3), 0.01 * delta);
  s.feedback.omega = 170;
  const ReplayResult unstable = ankle_error_replay(s, delta);
  EXPECT_GT(deviation_between(unstable, 0.0, 0.3), 100 * delta);
}

}  // namespace
}  // namespace gaitlab

namespace gaitlab {
namespace {

TEST(Feedback, PerJointGainsActOnEachJointsOwnAngle) {
  // An error d on the stance thigh's absolute angle th2 is an error of -d on
  // the stance knee (th2 - th1) and +d on the stance hip (th6 - th2): only
  // T2 and T6 answer, each with its own gain; a rate error alike with kd.
  const FiveLinkModel model;
  const PlannedMotion& plan = test::reference_plan();
  const PlanTorques input(model, plan);
  FeedbackSettings s;
  s.law = FeedbackLaw::pd;
  s.kp = Vector5(100, 200, 300, 400, 600);  // T1, T2, T3, T4, T6
  s.kd = Vector5(1, 2, 3, 4, 6);
  const FeedbackLoop loop(model, plan, input, s);
  const double t = 0.3, d = 1e-3, r = 2e-3;
  const KinematicSample p = plan.at(t);
  Eigen::Matrix<double, 10, 1> y;
  y << p.q, p.qd;
  y[1] += d;
  y[6] += r;
  const Vector5 fb = loop.torque(t, y.data()).feedback;
  Vector5 expected = Vector5::Zero();
  expected[1] = -(200 * d + 2 * r);  // T2: the knee angle's error is -d
  expected[4] = 600 * d + 6 * r;     // T6: the hip angle's error is +d
  EXPECT_LT((fb - expected).cwiseAbs().maxCoeff(), 1e-12);
  s.kp.reset();
  EXPECT_THROW(validate(s), std::invalid_argument);  // kd alone
}

}  // namespace
}  // namespace gaitlab

namespace gaitlab {
namespace {

TEST(Feedback, PdGainsFromTheWholeMassMatrixOrItsDiagonal) {
  // The same state error through both scalings: B^-1 M v (full) and
  // B^-1 diag(M) v (diagonal, Kp = M_jj w^2), v = w^2 e + 2 zeta w e'.
  const FiveLinkModel model;
  const PlannedMotion& plan = test::reference_plan();
  const PlanTorques input(model, plan);
  FeedbackSettings s;
  s.law = FeedbackLaw::pd;
  s.omega = 12;
  s.zeta = 0.7;
  const double t = 0.25;
  const KinematicSample p = plan.at(t);
  Eigen::Matrix<double, 10, 1> y;
  y << p.q, p.qd;
  y[0] -= 2e-3;
  y[8] += 5e-3;
  const Vector5 e = p.q - y.head<5>(), ed = p.qd - y.tail<5>();
  const Vector5 v = s.omega * s.omega * e + 2 * s.zeta * s.omega * ed;
  const Matrix5 M = mass_matrix(model, p.q);
  const Vector5 full = FeedbackLoop(model, plan, input, s).torque(t, y.data()).feedback;
  s.pd_diagonal = true;
  const Vector5 diagonal = FeedbackLoop(model, plan, input, s).torque(t, y.data()).feedback;
  EXPECT_LT((full - joint_torques(M * v)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((diagonal - joint_torques(M.diagonal().cwiseProduct(v))).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_GT((full - diagonal).cwiseAbs().maxCoeff(), 1e-3);
}

}  // namespace
}  // namespace gaitlab

namespace gaitlab {
namespace {

// The loop keeps the plan and its terms (pd's mass matrix, computed torque's
// plan torque) for its last 16 times. Every answer must be what a fresh
// loop gives, bit for bit: repeats 1 to 12 calls back, one 20 back (evicted
// by then), at states that differ between the calls.
TEST(Feedback, KeptPlanTermsAreFreshOnesBitForBit) {
  const FiveLinkModel model;
  const PlannedMotion plan = test::rough_plan();
  const PlanTorques input(model, plan);
  std::vector<double> times;
  for (int k = 0; k < 30; ++k) times.push_back(0.017 * k);
  for (int back : {1, 12, 4, 20, 2}) times.push_back(times[times.size() - back]);
  for (FeedbackLaw law : {FeedbackLaw::pd, FeedbackLaw::computed_torque}) {
    FeedbackSettings s;
    s.law = law;
    s.omega = 20;
    const FeedbackLoop kept(model, plan, input, s);
    int wrong = 0;
    for (std::size_t i = 0; i < times.size(); ++i) {
      const KinematicSample p = plan.at(times[i]);
      Eigen::Matrix<double, 10, 1> y;
      y << p.q, p.qd;
      y[i % 10] += 1e-3 * static_cast<double>(i + 1);  // a state error that changes
      const Vector5 a = kept.torque(times[i], y.data()).feedback;
      const Vector5 b = FeedbackLoop(model, plan, input, s).torque(times[i], y.data()).feedback;
      wrong += std::memcmp(a.data(), b.data(), sizeof(double) * 5) != 0;
      const KinematicSample& q = kept.plan_at(times[i]);
      wrong += std::memcmp(q.q.data(), p.q.data(), sizeof(double) * 5) != 0;
    }
    EXPECT_EQ(wrong, 0) << (law == FeedbackLaw::pd ? "pd" : "computed torque");
  }
}

}  // namespace
}  // namespace gaitlab
