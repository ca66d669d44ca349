// Test helpers: a matrix comparison that reports the worst entry, and seeded
// random model states (never an unseeded generator).
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "model/types.hpp"

namespace gaitlab::test {

// Passes when every |a - b| <= tolerance; otherwise names the worst entry.
template <typename A, typename B>
::testing::AssertionResult matrices_near(const Eigen::MatrixBase<A>& a,
                                         const Eigen::MatrixBase<B>& b, double tolerance) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure() << "shapes differ: " << a.rows() << "x" << a.cols()
                                         << " vs " << b.rows() << "x" << b.cols();
  }
  Eigen::Index wr = 0, wc = 0;
  double worst = 0.0;
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
      const double d = std::abs(a(r, c) - b(r, c));
      if (std::isnan(d)) {
        return ::testing::AssertionFailure()
               << "entry (" << r << "," << c << ") is NaN: " << a(r, c) << " vs " << b(r, c);
      }
      if (d > worst) {
        worst = d;
        wr = r;
        wc = c;
      }
    }
  }
  if (worst <= tolerance) return ::testing::AssertionSuccess();
  std::ostringstream s;
  s.precision(17);
  s << "worst entry (" << wr << "," << wc << "): " << a(wr, wc) << " vs " << b(wr, wc)
    << ", |diff| = " << worst << " > tolerance " << tolerance;
  return ::testing::AssertionFailure() << s.str();
}

// Random states around upright: angles within +-60 deg of 90 deg, rates
// within +-5 rad/s, accelerations within +-50 rad/s^2 (beyond walking's range).
class RandomStates {
 public:
  explicit RandomStates(std::uint64_t seed) : rng_(seed) {}
  Vector5 angles() {
    return Vector5::Constant(std::numbers::pi / 2) + uniform(std::numbers::pi / 3);
  }
  Vector5 rates() { return uniform(5.0); }
  Vector5 accelerations() { return uniform(50.0); }
  Vector5 torques() { return uniform(200.0); }
  Vector5 uniform(double half_width) {
    std::uniform_real_distribution<double> u(-half_width, half_width);
    Vector5 v;
    for (Eigen::Index i = 0; i < 5; ++i) v(i) = u(rng_);
    return v;
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace gaitlab::test
