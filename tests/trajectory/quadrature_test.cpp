#include "trajectory/quadrature.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace gaitlab {
namespace {

TEST(Quadrature, SimpsonIsExactOnCubics) {
  // Composite Simpson integrates polynomials up to degree 3 exactly.
  const auto f = [](double t) { return 2 - 3 * t + 0.5 * t * t - 1.25 * t * t * t; };
  const auto F = [](double t) {
    return 2 * t - 1.5 * t * t + t * t * t / 6 - 0.3125 * t * t * t * t;
  };
  for (int N : {2, 4, 10, 100}) {
    const double L = 1.7;
    std::vector<double> samples;
    for (int i = 0; i <= N; ++i) samples.push_back(f(L * i / N));
    EXPECT_NEAR(simpson_integral(samples, L), F(L), 1e-13) << "N = " << N;
  }
}

TEST(Quadrature, SimpsonConvergesAtFourthOrder) {
  // int_0^pi sin = 2; the error ratio between N and 2N tends to 16.
  const auto error = [](int N) {
    std::vector<double> s;
    for (int i = 0; i <= N; ++i) s.push_back(std::sin(std::numbers::pi * i / N));
    return std::abs(simpson_integral(s, std::numbers::pi) - 2.0);
  };
  EXPECT_NEAR(error(16) / error(32), 16.0, 0.1);
}

TEST(Quadrature, WeightsSumToTheLength) {
  double sum = 0;
  for (double w : simpson_weights(100, 0.61)) sum += w;
  EXPECT_NEAR(sum, 0.61, 1e-15);
}

TEST(Quadrature, RefusesOddOrTooFewIntervals) {
  EXPECT_THROW(simpson_weights(3, 1.0), std::invalid_argument);
  EXPECT_THROW(simpson_weights(0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab
