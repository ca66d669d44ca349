#include "model/joint_angles.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>
#include <random>

#include "model/dynamics.hpp"

namespace gaitlab {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

Vector5 random_vector(std::mt19937_64& rng, double low, double high) {
  std::uniform_real_distribution<double> u(low, high);
  Vector5 v;
  for (Eigen::Index j = 0; j < 5; ++j) v[j] = u(rng);
  return v;
}

TEST(JointAngles, UprightIsEveryJointAtZero) {
  const Vector5 upright = Vector5::Constant(std::numbers::pi / 2);
  EXPECT_EQ(joint_angles(upright), Vector5::Zero());
  EXPECT_EQ(absolute_angles(Vector5::Zero()), upright);
}

TEST(JointAngles, AreTheChainsRelativeRotations) {
  // Each joint angle is the child's absolute angle less its parent's, the
  // chain being ground -> shank1 -> thigh1 -> HAT -> thigh2 -> shank2.
  const Vector5 q{1.1, 1.7, 2.3, 0.9, 1.6};  // th1, th2, th3, th4, th6
  const Vector5 phi = joint_angles(q);
  EXPECT_DOUBLE_EQ(phi[kStanceAnkle], 1.1 - std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(phi[kStanceKnee], 1.7 - 1.1);
  EXPECT_DOUBLE_EQ(phi[kStanceHip], 1.6 - 1.7);
  EXPECT_DOUBLE_EQ(phi[kSwingHip], 2.3 - 1.6);
  EXPECT_DOUBLE_EQ(phi[kSwingKnee], 0.9 - 2.3);
}

TEST(JointAngles, TheMapsAreInverses) {
  // Mathematically exact; in floating point each of the ten sums and
  // differences on the way rounds by at most half an ulp of a value below
  // 4 pi, so the round trip is within 10 * eps * 4 pi / 2 (about 1.4e-14 rad).
  std::mt19937_64 rng(7);
  const double bound = 10 * kEps * 4 * std::numbers::pi / 2;
  for (int i = 0; i < 1000; ++i) {
    const Vector5 q = random_vector(rng, 0, 2 * std::numbers::pi);
    EXPECT_LE((absolute_angles(joint_angles(q)) - q).cwiseAbs().maxCoeff(), bound);
    const Vector5 phi = random_vector(rng, -std::numbers::pi, std::numbers::pi);
    EXPECT_LE((joint_angles(absolute_angles(phi)) - phi).cwiseAbs().maxCoeff(), bound);
    const Vector5 qd = random_vector(rng, -20, 20);
    EXPECT_LE((absolute_rates(joint_rates(qd)) - qd).cwiseAbs().maxCoeff(), 10 * kEps * 100 / 2);
  }
}

TEST(JointAngles, TorquesAreTheJointAnglesConjugateForces) {
  // The power of the joint torques over the joint rates equals that of the
  // spec's generalized forces over the absolute rates: T_j is the force
  // conjugate to phi_j, unchanged (a relative rounding of the two sums).
  std::mt19937_64 rng(11);
  for (int i = 0; i < 200; ++i) {
    const Vector5 torque = random_vector(rng, -300, 300);
    const Vector5 qd = random_vector(rng, -10, 10);
    const double joint_power = chain_torques(torque).dot(joint_rates(qd));
    const double generalized_power = generalized_forces(torque).dot(qd);
    const double scale = torque.cwiseAbs().sum() * qd.cwiseAbs().maxCoeff() * 2;
    EXPECT_NEAR(joint_power, generalized_power, 32 * kEps * scale);
  }
}

TEST(JointAngles, ChainOrderIsAPermutationOfTorqueOrder) {
  const Vector5 torque{1, 2, 3, 4, 6};  // T1, T2, T3, T4, T6
  EXPECT_EQ(chain_torques(torque), (Vector5{1, 2, 6, 3, 4}));
  EXPECT_EQ(torques_from_chain(chain_torques(torque)), torque);
}

}  // namespace
}  // namespace gaitlab
