#include "model/kinematics.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "model/dynamics.hpp"
#include "support/compare.hpp"

namespace gaitlab {
namespace {

using test::matrices_near;
using test::RandomStates;

constexpr double kPi = std::numbers::pi;

Vector2 u(double a) { return {std::cos(a), std::sin(a)}; }

TEST(Kinematics, UprightStanceHasBothFeetAtTheOrigin) {
  const FiveLinkModel model;
  const Vector5 q = Vector5::Constant(kPi / 2);
  const Landmarks x = landmark_positions(model, q);
  // Exact within a few ulps of the leg length: cos(pi/2) is 6e-17, not 0.
  constexpr double kUlps = 1e-15;
  EXPECT_TRUE(matrices_near(x.stance_knee, Vector2(0, 0.55), kUlps));
  EXPECT_TRUE(matrices_near(x.hip, Vector2(0, 0.95), kUlps));
  EXPECT_TRUE(matrices_near(x.swing_knee, Vector2(0, 0.55), kUlps));
  EXPECT_TRUE(matrices_near(x.swing_ankle, Vector2(0, 0), kUlps));
  // The swing foot points forward, perpendicular to the shank.
  EXPECT_TRUE(matrices_near(x.swing_toe, Vector2(0.2, 0), kUlps));
  const GaitMeasures m = gait_measures(model, q);
  EXPECT_NEAR(m.X1, 0.0, kUlps);
  EXPECT_NEAR(m.X2, 0.0, kUlps);
  EXPECT_NEAR(m.Y1, 0.0, kUlps);
  EXPECT_NEAR(m.toe_height, 0.0, kUlps);
}

TEST(Kinematics, ComsFollowTheSpecFormulas) {
  // c1 = A1 + D1 u(th1); c2 = K1 + D2 u(th2); c3 = H - D3 u(th3);
  // c4 = K2 - D4 u(th4); c6 = H + D6 u(th6)   (spec: "COMs").
  const FiveLinkModel model;
  const ModelParameters& p = model.parameters();
  RandomStates states(11);
  for (int trial = 0; trial < 20; ++trial) {
    const Vector5 q = states.angles();
    const Landmarks x = landmark_positions(model, q);
    BodyPoints expected;
    expected.col(kLink1) = x.stance_ankle + p.D1 * u(q(kLink1));
    expected.col(kLink2) = x.stance_knee + p.D2 * u(q(kLink2));
    expected.col(kLink3) = x.hip - p.D3 * u(q(kLink3));
    expected.col(kLink4) = x.swing_knee - p.D4 * u(q(kLink4));
    expected.col(kLink6) = x.hip + p.D6 * u(q(kLink6));
    EXPECT_TRUE(matrices_near(com_positions(model, q), expected, 1e-15));
    const Vector2 com = expected * model.masses() / model.total_mass();
    EXPECT_TRUE(matrices_near(body_com(model, q), com, 1e-15));
  }
}

TEST(Kinematics, VelocitiesAreTimeDerivativesOfPositions) {
  // Central difference along q(t) = q + t qd: truncation error h^2/6 |x'''|
  // ~ 1e-12 for h = 1e-6 and |x'''| ~ L |qd|^3 ~ 100; roundoff eps / h ~ 2e-10.
  const FiveLinkModel model;
  RandomStates states(12);
  const double h = 1e-6;
  const double tolerance = 1e-8;
  for (int trial = 0; trial < 20; ++trial) {
    const Vector5 q = states.angles();
    const Vector5 qd = states.rates();
    const Landmarks plus = landmark_positions(model, q + h * qd);
    const Landmarks minus = landmark_positions(model, q - h * qd);
    const Landmarks v = landmark_velocities(model, q, qd);
    const auto fd = [&](const Vector2& a, const Vector2& b) -> Vector2 {
      return (a - b) / (2 * h);
    };
    EXPECT_TRUE(matrices_near(v.stance_knee, fd(plus.stance_knee, minus.stance_knee), tolerance));
    EXPECT_TRUE(matrices_near(v.hip, fd(plus.hip, minus.hip), tolerance));
    EXPECT_TRUE(matrices_near(v.swing_knee, fd(plus.swing_knee, minus.swing_knee), tolerance));
    EXPECT_TRUE(matrices_near(v.swing_ankle, fd(plus.swing_ankle, minus.swing_ankle), tolerance));
    EXPECT_TRUE(matrices_near(v.swing_toe, fd(plus.swing_toe, minus.swing_toe), tolerance));
    const BodyPoints com_fd =
        (com_positions(model, q + h * qd) - com_positions(model, q - h * qd)) / (2 * h);
    EXPECT_TRUE(matrices_near(com_velocities(model, q, qd), com_fd, tolerance));
    const Vector2 body_fd = (body_com(model, q + h * qd) - body_com(model, q - h * qd)) / (2 * h);
    EXPECT_TRUE(matrices_near(body_com_velocity(model, q, qd), body_fd, tolerance));
  }
}

TEST(Kinematics, ChainPointsAreTheHipAndSwingAnkle) {
  const FiveLinkModel model;
  RandomStates states(15);
  const Vector5 q = states.angles();
  const Landmarks x = landmark_positions(model, q);
  EXPECT_TRUE(matrices_near(position(hip_point(model), q), x.hip, 1e-15));
  EXPECT_TRUE(matrices_near(position(swing_ankle_point(model), q), x.swing_ankle, 1e-15));
}

TEST(Kinematics, ChainPointJacobiansMatchFiniteDifferences) {
  // h = 1e-6: truncation h^2/6 L |qd| ~ 1e-12, roundoff eps / h ~ 2e-10.
  const FiveLinkModel model;
  RandomStates states(16);
  const double h = 1e-6;
  const Vector5 q = states.angles(), qd = states.rates();
  const Landmarks v = landmark_velocities(model, q, qd);
  const ChainPoint points[] = {hip_point(model), swing_ankle_point(model)};
  const Vector2 velocities[] = {v.hip, v.swing_ankle};
  for (int p = 0; p < 2; ++p) {
    const ChainPoint& point = points[p];
    Eigen::Matrix<double, 2, 5> J_fd, dv_fd;
    for (Eigen::Index k = 0; k < 5; ++k) {
      const Vector5 e = h * Vector5::Unit(k);
      J_fd.col(k) = (position(point, q + e) - position(point, q - e)) / (2 * h);
      dv_fd.col(k) = (jacobian(point, q + e) * qd - jacobian(point, q - e) * qd) / (2 * h);
    }
    EXPECT_TRUE(matrices_near(jacobian(point, q), J_fd, 1e-8));
    EXPECT_TRUE(matrices_near(velocity_angle_derivative(point, q, qd), dv_fd, 1e-8));
    EXPECT_TRUE(matrices_near(jacobian(point, q) * qd, velocities[p], 1e-14));
  }
}

TEST(Kinematics, PotentialEnergyIsWeightTimesComHeight) {
  const FiveLinkModel model;
  RandomStates states(13);
  for (int trial = 0; trial < 10; ++trial) {
    const Vector5 q = states.angles();
    const double expected = model.total_mass() * model.parameters().g * body_com(model, q).y();
    EXPECT_NEAR(potential_energy(model, q), expected, 1e-12 * std::abs(expected));
  }
}

TEST(Kinematics, ActuatorPowersSumToGeneralizedPower) {
  // Virtual work: sum of actuator powers = Q . qd for Q = Q(T) (spec map).
  RandomStates states(14);
  for (int trial = 0; trial < 10; ++trial) {
    const Vector5 qd = states.rates();
    const Vector5 T = states.torques();
    EXPECT_NEAR(actuator_powers(qd, T).sum(), generalized_forces(T).dot(qd), 1e-11);
  }
}

TEST(Kinematics, ActuatorPowerUsesTheRelativeJointRate) {
  // Only the stance knee flexing (th2 moving alone): T2 does work at rate
  // thd2, T6 at -thd2 (thigh turns under the HAT), the rest none.
  Vector5 qd = Vector5::Zero();
  qd(kLink2) = 2.0;
  const Vector5 T = Vector5::Ones();
  const Vector5 P = actuator_powers(qd, T);
  EXPECT_EQ(P(kLink1), 0.0);
  EXPECT_EQ(P(kLink2), 2.0);
  EXPECT_EQ(P(kLink6), -2.0);
  EXPECT_EQ(P(kLink3), 0.0);
  EXPECT_EQ(P(kLink4), 0.0);
}

}  // namespace
}  // namespace gaitlab
