#include "integrators/cubic_b_splines.hpp"

#include <gtest/gtest.h>

#include <boost/math/interpolators/cardinal_cubic_b_spline.hpp>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

namespace gaitlab {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Five noisy channels of different scales on one grid, compared with Boost's
// spline of each channel at the knots, midway, just inside and outside both
// ends, and at random points: every value must carry Boost's bits (the class
// exists to be Boost's spline, evaluated faster, so no tolerance applies).
void expect_boost_bits(std::size_t n, double a, double h, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<Vector5> samples(n);
  const Vector5 scale(250.0, 120.0, 40.0, 3.0, 1e-3);
  for (std::size_t i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < 5; ++j) {
      samples[i](j) = scale(j) * (std::sin(0.37 * static_cast<double>(i) + j) + 0.1 * noise(rng));
    }
  }
  const CubicBSplines splines(samples, a, h);
  std::vector<boost::math::interpolators::cardinal_cubic_b_spline<double>> boost;
  std::vector<double> column(n);
  for (Eigen::Index j = 0; j < 5; ++j) {
    for (std::size_t i = 0; i < n; ++i) column[i] = samples[i](j);
    boost.emplace_back(column.data(), column.size(), a, h);
  }
  std::vector<double> xs;
  const double b = a + h * static_cast<double>(n - 1);
  for (std::size_t i = 0; i < n; ++i) {
    xs.push_back(a + h * static_cast<double>(i));
    xs.push_back(a + h * (static_cast<double>(i) + 0.5));
  }
  for (double x : {a, b, std::nextafter(a, b), std::nextafter(b, a), a - 0.3 * h, b + 0.3 * h,
                   a - 3 * h, b + 3 * h}) {
    xs.push_back(x);
  }
  std::uniform_real_distribution<double> anywhere(a, b);
  for (int i = 0; i < 2000; ++i) xs.push_back(anywhere(rng));
  for (double x : xs) {
    const Vector5 z = splines(x);
    for (Eigen::Index j = 0; j < 5; ++j) {
      ASSERT_TRUE(same_bits(z(j), boost[j](x)))
          << "channel " << j << " at x = " << x << ": " << z(j) << " against " << boost[j](x);
    }
  }
}

TEST(CubicBSplines, EveryValueIsBoostsSplineBitForBit) {
  expect_boost_bits(5, 0.0, 0.01, 1);       // the fewest samples the end estimates allow
  expect_boost_bits(87, 0.0, 0.01, 2);      // a 100 Hz table of the default plan's length
  expect_boost_bits(1201, -0.25, 1e-3, 3);  // 1 kHz, not starting at 0
}

TEST(CubicBSplines, RefusesTooFewSamplesAndNonFiniteValues) {
  std::vector<Vector5> four(4, Vector5::Ones());
  EXPECT_THROW(CubicBSplines(four, 0.0, 0.01), std::invalid_argument);
  std::vector<Vector5> samples(6, Vector5::Ones());
  samples[3](2) = std::nan("");
  EXPECT_THROW(CubicBSplines(samples, 0.0, 0.01), std::invalid_argument);
  samples[3](2) = 1.0;
  EXPECT_THROW(CubicBSplines(samples, 0.0, 0.0), std::invalid_argument);
  EXPECT_NO_THROW(CubicBSplines(samples, 0.0, 0.01));
}

}  // namespace
}  // namespace gaitlab
