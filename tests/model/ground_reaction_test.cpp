#include "model/ground_reaction.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "model/dynamics.hpp"
#include "model/kinematics.hpp"
#include "support/compare.hpp"
#include "trajectory/sample_motion.hpp"

namespace gaitlab {
namespace {

using test::matrices_near;
using test::RandomStates;

double weight(const FiveLinkModel& m) { return m.total_mass() * m.parameters().g; }

// Standing still the ground carries the weight and nothing else, and the
// centre of pressure lies under the body's COM: upright (all links at 90
// deg, COM over the ankle) and in any other posture held at rest, where
// T1 = M g x_com (the weight's moment about the ankle) and so x_p = x_com.
TEST(GroundReaction, StandingStillCarriesTheWeightUnderTheCom) {
  const FiveLinkModel model;
  const Vector5 zero = Vector5::Zero();
  const FootLoad upright =
      stance_foot_load(model, Vector5::Constant(std::numbers::pi / 2), zero, zero);
  EXPECT_EQ(upright.force.x(), 0.0);
  EXPECT_DOUBLE_EQ(upright.force.y(), weight(model));
  EXPECT_NEAR(upright.centre_of_pressure(), 0.0, 1e-15);
  RandomStates states(31);
  for (int trial = 0; trial < 20; ++trial) {
    const Vector5 q = states.angles();
    const FootLoad load = stance_foot_load(model, q, zero, zero);
    EXPECT_EQ(load.force.x(), 0.0);
    EXPECT_DOUBLE_EQ(load.force.y(), weight(model));
    // T1 is a sum of five moments of up to ~500 N m: 1e-12 m of roundoff.
    EXPECT_NEAR(load.centre_of_pressure(), body_com(model, q).x(), 1e-12);
    EXPECT_EQ(load.friction_needed(), 0.0);
  }
}

// Along the analytic sample motion (exact q, qd at any t), the force is the
// rate of the body's momentum p = M c' plus its weight, p' by a central
// difference of step h = 1e-5 s: truncation h^2/6 |p'''| ~ 1e-6 N (|p'''| ~
// M w^4 A L ~ 6e4 N/s^2 at w = 2 pi rad/s), roundoff eps |p| / h ~ 4e-9 N;
// the 1e-4 N tolerance is 100 times the larger.
TEST(GroundReaction, ForceIsTheRateOfMomentumPlusTheWeight) {
  const FiveLinkModel model;
  const SampleMotion motion;
  const double h = 1e-5;
  const auto momentum = [&](double t) {
    const KinematicSample s = sample_motion_at(motion, t);
    return Vector2(model.total_mass() * body_com_velocity(model, s.q, s.qd));
  };
  for (double t = 0.05; t < 1; t += 0.1) {
    const KinematicSample s = sample_motion_at(motion, t);
    const Vector2 expected =
        (momentum(t + h) - momentum(t - h)) / (2 * h) + Vector2(0, weight(model));
    EXPECT_TRUE(matrices_near(ground_force(model, s.q, s.qd, s.qdd), expected, 1e-4)) << t;
  }
}

// The massless foot's moment balance puts x_p Fy = T1; the whole body's
// about the ankle says x_p Fy = dL_A/dt + M g x_com (L_A = sum_b m_b c_b x
// v_b + I_b thd_b, the angular momentum about the ankle). So T1 from the
// inverse dynamics equals that rate, by the same central difference
// (|L'''| ~ 1e5 N m / s^2 gives truncation ~2e-6 N m, roundoff ~1e-8).
TEST(GroundReaction, CentreOfPressureBalancesTheBodysAngularMomentum) {
  const FiveLinkModel model;
  const SampleMotion motion;
  const double h = 1e-5;
  const auto angular_momentum = [&](double t) {
    const KinematicSample s = sample_motion_at(motion, t);
    const BodyPoints c = com_positions(model, s.q), v = com_velocities(model, s.q, s.qd);
    double L = 0;
    for (Eigen::Index b = 0; b < 5; ++b) {
      L += model.masses()(b) * (c(0, b) * v(1, b) - c(1, b) * v(0, b)) +
           model.inertias()(b) * s.qd(b);
    }
    return L;
  };
  for (double t = 0.05; t < 1; t += 0.1) {
    const KinematicSample s = sample_motion_at(motion, t);
    const FootLoad load = stance_foot_load(model, s.q, s.qd, s.qdd);
    const double rate = (angular_momentum(t + h) - angular_momentum(t - h)) / (2 * h);
    const double moment = rate + weight(model) * body_com(model, s.q).x();
    EXPECT_NEAR(load.ankle_torque, moment, 1e-4) << t;
    EXPECT_NEAR(load.centre_of_pressure() * load.force.y(), moment, 1e-4) << t;
  }
}

// Every partial against a central difference of step 1e-6: F is linear in
// qdd and quadratic in qd (exact but for roundoff eps |F| / h ~ 2e-7 N);
// in q the truncation h^2/6 |F'''| ~ 1e-9. Tolerance 1e-5 N per unit.
TEST(GroundReaction, DerivativesMatchCentralDifferences) {
  const FiveLinkModel model;
  RandomStates states(32);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Vector5 q = states.angles(), qd = states.rates(), qdd = states.accelerations();
    const GroundForceDerivatives d = ground_force_derivatives(model, link_trig(q), qd, qdd);
    EXPECT_TRUE(matrices_near(d.force, ground_force(model, q, qd, qdd), 0.0));
    Eigen::Matrix<double, 2, 5> dq, dqd, dqdd;
    for (Eigen::Index k = 0; k < 5; ++k) {
      const Vector5 e = h * Vector5::Unit(k);
      dq.col(k) =
          (ground_force(model, q + e, qd, qdd) - ground_force(model, q - e, qd, qdd)) / (2 * h);
      dqd.col(k) =
          (ground_force(model, q, qd + e, qdd) - ground_force(model, q, qd - e, qdd)) / (2 * h);
      dqdd.col(k) =
          (ground_force(model, q, qd, qdd + e) - ground_force(model, q, qd, qdd - e)) / (2 * h);
    }
    EXPECT_TRUE(matrices_near(d.d_angles, dq, 1e-5));
    EXPECT_TRUE(matrices_near(d.d_rates, dqd, 1e-5));
    EXPECT_TRUE(matrices_near(d.d_accelerations, dqdd, 1e-5));
  }
}

// Each row is zero on its boundary, negative inside and positive beyond,
// on both sides of a two-sided bound; its Jacobian matches a central
// difference (the rows are at most quadratic in the load, so the central
// difference of step 1 N is exact but for roundoff, ~1e-16 relative).
TEST(GroundReaction, ContactRowsChangeSignAtTheFootsEdgesAndFrictionLimit) {
  const FiveLinkModel model;
  const ContactLimits c = stance_contact_limits(model, 0.05);
  ASSERT_EQ(c.foot.heel, model.parameters().heel0);
  ASSERT_EQ(c.foot.toe, model.parameters().L0);
  const double Fy = weight(model);
  const auto rows = [&](double Fx, double Fy_, double T) {
    return contact_constraints(c, FootLoad{{Fx, Fy_}, T});
  };
  // Inside: CoP mid-foot, friction half the limit, load well above minimum.
  for (double g : rows(0.3 * c.mu * Fy, Fy, 0.05 * Fy)) EXPECT_LT(g, 0);
  // Rows of order 1: roundoff ~1e-15 on the boundary.
  EXPECT_NEAR(rows(0, Fy, c.foot.toe * Fy)[kPressure], 0, 1e-14);
  EXPECT_GT(rows(0, Fy, (c.foot.toe + 0.01) * Fy)[kPressure], 0);
  EXPECT_NEAR(rows(0, Fy, -c.foot.heel * Fy)[kPressure], 0, 1e-14);
  EXPECT_GT(rows(0, Fy, -(c.foot.heel + 0.01) * Fy)[kPressure], 0);
  EXPECT_LT(rows(0, Fy, -(c.foot.heel - 0.01) * Fy)[kPressure], 0);
  EXPECT_NEAR(rows(c.mu * Fy, Fy, 0)[kFriction], 0, 1e-14);
  EXPECT_NEAR(rows(-c.mu * Fy, Fy, 0)[kFriction], 0, 1e-14);
  EXPECT_GT(rows(1.01 * c.mu * Fy, Fy, 0)[kFriction], 0);
  EXPECT_GT(rows(-1.01 * c.mu * Fy, Fy, 0)[kFriction], 0);
  EXPECT_NEAR(rows(0, c.min_normal_force, 0)[kNormalForce], 0, 1e-15);
  EXPECT_GT(rows(0, 0.5 * c.min_normal_force, 0)[kNormalForce], 0);
  const FootLoad at{{100, 700}, 20};
  const Eigen::Matrix<double, kContactRows, 3> J = contact_constraint_jacobian(c, at);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d step = Eigen::Vector3d::Unit(k);
    const ContactConstraints plus = rows(100 + step(0), 700 + step(1), 20 + step(2));
    const ContactConstraints minus = rows(100 - step(0), 700 - step(1), 20 - step(2));
    for (int r = 0; r < kContactRows; ++r) {
      EXPECT_NEAR((plus[r] - minus[r]) / 2, J(r, k), 1e-15) << "row " << r << ", column " << k;
    }
  }
}

}  // namespace
}  // namespace gaitlab
