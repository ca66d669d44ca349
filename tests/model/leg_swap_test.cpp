#include "model/leg_swap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <Eigen/LU>

#include "model/kinematics.hpp"

namespace gaitlab {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// A double-support state: the swing ankle on the ground (Y1 = 0) at rest
// (its velocity zero), from seeded stance-leg angles and rates.
struct SupportState {
  Vector5 q, qd;
};

SupportState double_support(const FiveLinkModel& model, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const ModelParameters& p = model.parameters();
  Vector5 q;
  double s4 = 2;
  while (std::abs(s4) > 0.99) {  // rejection: a posture the swing leg can reach
    q << (70 + 10 * u(rng)) * kDeg, (75 + 10 * u(rng)) * kDeg, (110 + 10 * u(rng)) * kDeg, 0,
        (90 + 10 * u(rng)) * kDeg;
    // Y1 = L1 s1 + L2 s2 - L3 s3 - L4 s4 = 0 with the shank behind the knee.
    s4 = (p.L1 * std::sin(q(0)) + p.L2 * std::sin(q(1)) - p.L3 * std::sin(q(2))) / p.L4;
  }
  q(3) = std::numbers::pi - std::asin(s4);
  Vector5 qd;
  qd << 2 * u(rng), 2 * u(rng), 0, 0, u(rng);
  // Solve the swing leg's rates from J_ankle qd = 0 (a 2 x 2 system).
  const Eigen::Matrix<double, 2, 5> J = jacobian(swing_ankle_point(model), q);
  const Vector2 rhs = -(J.col(0) * qd(0) + J.col(1) * qd(1) + J.col(4) * qd(4));
  Eigen::Matrix2d A;
  A << J.col(2), J.col(3);
  qd.segment<2>(2) = A.inverse() * rhs;  // well conditioned: the knee is bent
  return {q, qd};
}

TEST(LegSwap, IsAnInvolution) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, std::numbers::pi);
  for (int k = 0; k < 20; ++k) {
    Vector5 q;
    for (double& v : q) v = u(rng);
    EXPECT_EQ(swap_legs(swap_legs(q)), q);  // a permutation: exact
    EXPECT_EQ(swap_legs(q)(0), q(3));
    EXPECT_EQ(swap_legs(q)(1), q(2));
    EXPECT_EQ(swap_legs(q)(4), q(4));
  }
}

TEST(LegSwap, PreservesEnergyWithTheSwingFootOnTheGroundAtRest) {
  const FiveLinkModel model;
  ASSERT_EQ(leg_asymmetry(model.parameters()), "");
  std::mt19937_64 rng(11);
  for (int k = 0; k < 20; ++k) {
    const SupportState s = double_support(model, rng);
    ASSERT_NEAR(position(swing_ankle_point(model), s.q).y(), 0.0, 1e-14);
    const double ke = kinetic_energy(model, s.q, s.qd);
    const double pe = potential_energy(model, s.q);
    // The same body seen from the other foot: equal up to the roundoff of
    // sums of ~10 terms of this size.
    EXPECT_NEAR(kinetic_energy(model, swap_legs(s.q), swap_legs(s.qd)), ke, 1e-12 * (ke + 1));
    EXPECT_NEAR(potential_energy(model, swap_legs(s.q)), pe, 1e-12 * pe);
    // And the hip is the same point: its height agrees.
    EXPECT_NEAR(position(hip_point(model), swap_legs(s.q)).y(), position(hip_point(model), s.q).y(),
                1e-14);
  }
}

TEST(LegSwap, DoesNotPreserveEnergyWhenTheSwingFootMoves) {
  // The control for the test above: a moving swing ankle carries kinetic
  // energy that the swapped frame (its stance foot pinned) cannot see.
  const FiveLinkModel model;
  std::mt19937_64 rng(11);
  SupportState s = double_support(model, rng);
  s.qd(3) += 1.0;
  EXPECT_GT(std::abs(kinetic_energy(model, swap_legs(s.q), swap_legs(s.qd)) -
                     kinetic_energy(model, s.q, s.qd)),
            0.1);
}

TEST(LegSwap, NamesTheFirstAsymmetry) {
  ModelParameters p;
  EXPECT_EQ(leg_asymmetry(p), "");
  p.M1 = 5;
  EXPECT_EQ(leg_asymmetry(p), "model.M1 = 5 differs from model.M4 = 4.8760000000000003");
  p = {};
  p.D4 = 0.25;
  EXPECT_NE(leg_asymmetry(p).find("model.D1"), std::string::npos);
}

}  // namespace
}  // namespace gaitlab
