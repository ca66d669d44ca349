#include "model/dynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "model/kinematics.hpp"
#include "support/compare.hpp"
#include "trajectory/sample_motion.hpp"

namespace gaitlab {
namespace {

using test::matrices_near;
using test::RandomStates;

Vector5 unit(Eigen::Index j) { return Vector5::Unit(j); }

TEST(Dynamics, MassMatrixIsSymmetricPositiveDefinite) {
  const FiveLinkModel model;
  RandomStates states(21);
  for (int trial = 0; trial < 100; ++trial) {
    const Matrix5 M = mass_matrix(model, states.angles());
    EXPECT_TRUE(matrices_near(M, M.transpose(), 1e-14 * M.norm()));
    const Eigen::SelfAdjointEigenSolver<Matrix5> eig(M);
    // The smallest eigenvalue is bounded below by the smallest link inertia
    // plus mass effects; anything near zero would be a modelling error.
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.1);
  }
}

TEST(Dynamics, MassMatrixIsTheHessianOfKineticEnergy) {
  // KE is exactly quadratic in qd, so polarization is exact up to roundoff:
  // M_jk = KE(e_j + e_k) - KE(e_j) - KE(e_k). KE here is summed from the COM
  // velocities, an independent route from M's closed form.
  const FiveLinkModel model;
  RandomStates states(22);
  for (int trial = 0; trial < 20; ++trial) {
    const Vector5 q = states.angles();
    Matrix5 hessian;
    for (Eigen::Index j = 0; j < 5; ++j) {
      for (Eigen::Index k = 0; k < 5; ++k) {
        hessian(j, k) = kinetic_energy(model, q, unit(j) + unit(k)) -
                        kinetic_energy(model, q, unit(j)) - kinetic_energy(model, q, unit(k));
      }
    }
    EXPECT_TRUE(matrices_near(mass_matrix(model, q), hessian, 1e-12));
  }
}

TEST(Dynamics, VelocityTermsMatchTheLagrangianByFiniteDifferences) {
  // With qdd = 0, Euler-Lagrange gives c = d/dt(dKE/dqd) - dKE/dq
  //   = [p(q + h qd) - p(q - h qd)] / 2h - dKE/dq,   p = dKE/dqd,
  // where p is exact by a central difference of unit step (KE quadratic in
  // qd). Outer step h = 1e-5: truncation h^2/6 |KE'''| ~ 1e-8 and roundoff
  // eps |KE| / h ~ 2e-8 for KE ~ 1e3 J, so 1e-6 N m leaves a 50x margin.
  const FiveLinkModel model;
  RandomStates states(23);
  const double h = 1e-5;
  const auto momentum = [&](const Vector5& q, const Vector5& qd) {
    Vector5 p;
    for (Eigen::Index j = 0; j < 5; ++j) {
      p(j) =
          0.5 * (kinetic_energy(model, q, qd + unit(j)) - kinetic_energy(model, q, qd - unit(j)));
    }
    return p;
  };
  for (int trial = 0; trial < 20; ++trial) {
    const Vector5 q = states.angles();
    const Vector5 qd = states.rates();
    const Vector5 dp_dt = (momentum(q + h * qd, qd) - momentum(q - h * qd, qd)) / (2 * h);
    Vector5 dke_dq;
    for (Eigen::Index j = 0; j < 5; ++j) {
      dke_dq(j) = (kinetic_energy(model, q + h * unit(j), qd) -
                   kinetic_energy(model, q - h * unit(j), qd)) /
                  (2 * h);
    }
    EXPECT_TRUE(matrices_near(velocity_terms(model, q, qd), dp_dt - dke_dq, 1e-6));
  }
}

TEST(Dynamics, GravityTermsAreTheGradientOfPotentialEnergy) {
  // Central difference, h = 1e-5: errors ~ 1e-8 for PE ~ 700 J (as above).
  const FiveLinkModel model;
  RandomStates states(24);
  const double h = 1e-5;
  for (int trial = 0; trial < 20; ++trial) {
    const Vector5 q = states.angles();
    Vector5 gradient;
    for (Eigen::Index j = 0; j < 5; ++j) {
      gradient(j) =
          (potential_energy(model, q + h * unit(j)) - potential_energy(model, q - h * unit(j))) /
          (2 * h);
    }
    EXPECT_TRUE(matrices_near(gravity_terms(model, q), gradient, 1e-6));
  }
}

TEST(Dynamics, StaticHoldingTorquesBalanceTheWeightAboveEachJoint) {
  // At rest each actuator carries the weight of everything beyond it:
  // T = g sum_b m_b (x_b - x_joint) over the bodies the joint supports.
  const FiveLinkModel model;
  const double g = model.parameters().g;
  const Vector5& m = model.masses();
  Vector5 q;
  q << 1.35, 1.75, 1.95, 2.3, 1.45;  // a tilted pose: stance leaning back, swing leg ahead
  const Landmarks x = landmark_positions(model, q);
  const BodyPoints c = com_positions(model, q);
  const auto moment = [&](std::initializer_list<Eigen::Index> bodies, const Vector2& joint) {
    double sum = 0;
    for (Eigen::Index b : bodies) sum += m(b) * (c(0, b) - joint.x());
    return g * sum;
  };
  Vector5 expected;
  expected(kLink1) = moment({kLink1, kLink2, kLink3, kLink4, kLink6}, x.stance_ankle);
  expected(kLink2) = moment({kLink2, kLink3, kLink4, kLink6}, x.stance_knee);
  expected(kLink6) = moment({kLink6, kLink3, kLink4}, x.hip);
  expected(kLink3) = moment({kLink3, kLink4}, x.hip);
  expected(kLink4) = moment({kLink4}, x.swing_knee);
  const Vector5 T = inverse_dynamics(model, q, Vector5::Zero(), Vector5::Zero());
  EXPECT_TRUE(matrices_near(T, expected, 1e-11));
  // And the pose is not trivially balanced: every joint carries load.
  EXPECT_GT(expected.cwiseAbs().minCoeff(), 1.0);
}

TEST(Dynamics, TorqueAndGeneralizedForceMapsAreInverses) {
  RandomStates states(25);
  for (int trial = 0; trial < 20; ++trial) {
    const Vector5 T = states.torques();
    EXPECT_TRUE(matrices_near(joint_torques(generalized_forces(T)), T, 1e-12));
    EXPECT_TRUE(matrices_near(generalized_forces(joint_torques(T)), T, 1e-12));
  }
}

TEST(Dynamics, ForwardAndInverseDynamicsRoundTrip) {
  // Tolerance: cond(M) ~ 1e2 times eps times |qdd|, |T| up to ~1e3.
  const FiveLinkModel model;
  RandomStates states(26);
  for (int trial = 0; trial < 100; ++trial) {
    const Vector5 q = states.angles();
    const Vector5 qd = states.rates();
    const Vector5 qdd = states.accelerations();
    const Vector5 T = inverse_dynamics(model, q, qd, qdd);
    EXPECT_TRUE(matrices_near(forward_dynamics(model, q, qd, T), qdd, 1e-9));
    const Vector5 T2 = states.torques();
    EXPECT_TRUE(matrices_near(inverse_dynamics(model, q, qd, forward_dynamics(model, q, qd, T2)),
                              T2, 1e-9));
  }
}

TEST(Dynamics, InverseDynamicsIsMassMatrixPlusBiasTerms) {
  const FiveLinkModel model;
  RandomStates states(27);
  const Vector5 q = states.angles(), qd = states.rates(), qdd = states.accelerations();
  const Vector5 Q =
      mass_matrix(model, q) * qdd + velocity_terms(model, q, qd) + gravity_terms(model, q);
  EXPECT_TRUE(matrices_near(inverse_dynamics_generalized(model, q, qd, qdd), Q, 1e-10));
}

TEST(Dynamics, EnergyRateEqualsActuatorPowerAlongTheSampleMotion) {
  // d(KE + PE)/dt by a central difference in time on the analytic motion
  // (h = 1e-5 s: truncation h^2/6 |E'''| ~ 1e-7 W for |E'''| ~ 1e4 W/s^2,
  // roundoff eps |E| / h ~ 2e-8 W) against the torques' power.
  const FiveLinkModel model;
  const SampleMotion motion;
  const auto energy = [&](double t) {
    const KinematicSample s = sample_motion_at(motion, t);
    return kinetic_energy(model, s.q, s.qd) + potential_energy(model, s.q);
  };
  const double h = 1e-5;
  double largest_power = 0;
  for (int i = 1; i < 100; ++i) {
    const double t = i * 0.01;
    const KinematicSample s = sample_motion_at(motion, t);
    const Vector5 T = inverse_dynamics(model, s.q, s.qd, s.qdd);
    const double power = actuator_powers(s.qd, T).sum();
    const double energy_rate = (energy(t + h) - energy(t - h)) / (2 * h);
    EXPECT_NEAR(energy_rate, power, 1e-5) << "t = " << t;
    largest_power = std::max(largest_power, std::abs(power));
  }
  EXPECT_GT(largest_power, 50.0);  // the check is not on a motionless body
}

TEST(Dynamics, InverseDynamicsDerivativesMatchCentralDifferences) {
  // h = 1e-6 on Q of size ~1e3 N m: truncation h^2/6 times Q's third
  // derivative ~ 1e-9, roundoff eps |Q| / h ~ 2e-7; bound 1e-5 N m per unit.
  const FiveLinkModel model;
  RandomStates states(28);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Vector5 q = states.angles(), qd = states.rates(), qdd = states.accelerations();
    const InverseDynamicsDerivatives d = inverse_dynamics_derivatives(model, q, qd, qdd);
    EXPECT_TRUE(
        matrices_near(d.generalized, inverse_dynamics_generalized(model, q, qd, qdd), 1e-10));
    Matrix5 dq, dqd, dqdd;
    for (Eigen::Index k = 0; k < 5; ++k) {
      const Vector5 e = h * unit(k);
      dq.col(k) = (inverse_dynamics_generalized(model, q + e, qd, qdd) -
                   inverse_dynamics_generalized(model, q - e, qd, qdd)) /
                  (2 * h);
      dqd.col(k) = (inverse_dynamics_generalized(model, q, qd + e, qdd) -
                    inverse_dynamics_generalized(model, q, qd - e, qdd)) /
                   (2 * h);
      dqdd.col(k) = (inverse_dynamics_generalized(model, q, qd, qdd + e) -
                     inverse_dynamics_generalized(model, q, qd, qdd - e)) /
                    (2 * h);
    }
    EXPECT_TRUE(matrices_near(d.d_angles, dq, 1e-5));
    EXPECT_TRUE(matrices_near(d.d_rates, dqd, 1e-5));
    EXPECT_TRUE(matrices_near(d.d_accelerations, dqdd, 1e-5));
    EXPECT_TRUE(matrices_near(d.d_accelerations, mass_matrix(model, q), 1e-12));
  }
}

TEST(Dynamics, TorqueMapIsTheDerivativeOfJointTorques) {
  RandomStates states(29);
  const Vector5 Q = states.torques();
  EXPECT_TRUE(matrices_near(torque_map() * Q, joint_torques(Q), 1e-12));
}

TEST(Dynamics, NonFiniteInputGivesNonFiniteOutputWithoutThrowing) {
  const FiveLinkModel model;
  Vector5 q = Vector5::Constant(1.5);
  q(kLink3) = std::numeric_limits<double>::quiet_NaN();
  const Vector5 qdd = forward_dynamics(model, q, Vector5::Zero(), Vector5::Zero());
  EXPECT_FALSE(qdd.allFinite());
}

}  // namespace
}  // namespace gaitlab
