#include "signal/noise.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace gaitlab {
namespace {

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

double variance(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return s / (v.size() - 1);
}

TEST(Noise, WhiteNoiseHasItsMeanAndVarianceWithinSamplingError) {
  // n = 1e5 draws: the sample mean's standard error is sigma / sqrt(n), the
  // sample variance's sigma^2 sqrt(2 / (n - 1)); both checked at 5 standard errors.
  const std::size_t n = 100000;
  const double sigma = 0.3;
  Rng rng = seeded_rng(11, {0, 0});
  const std::vector<double> v = white_noise(rng, n, sigma);
  EXPECT_NEAR(mean(v), 0.0, 5 * sigma / std::sqrt(n));
  EXPECT_NEAR(variance(v), sigma * sigma, 5 * sigma * sigma * std::sqrt(2.0 / (n - 1)));
}

TEST(Noise, BandLimitedNoiseHasTheRequestedSpread) {
  // Low-passed at 10 Hz of 100 Hz, successive samples are correlated: about
  // 2 fc / fs = 0.2 of the samples are independent, so the variance's
  // standard error is sigma^2 sqrt(2 / (0.2 n)); checked at 5 of them.
  const std::size_t n = 200000;
  const double sigma = 2.0;
  Rng rng = seeded_rng(12, {0, 0});
  const std::vector<double> v = band_limited_noise(rng, n, sigma, 10, 100);
  EXPECT_NEAR(variance(v), sigma * sigma, 5 * sigma * sigma * std::sqrt(2.0 / (0.2 * n)));
  // And it is smooth: neighbours correlate strongly, unlike white noise.
  double lag1 = 0;
  for (std::size_t i = 1; i < n; ++i) lag1 += v[i] * v[i - 1];
  EXPECT_GT(lag1 / (n - 1) / variance(v), 0.8);
}

TEST(Noise, StreamsDependOnlyOnTheirSeedAndKey) {
  Rng a = seeded_rng(5, {1, 2}), b = seeded_rng(5, {1, 2}), c = seeded_rng(5, {1, 3});
  const std::vector<double> x = white_noise(a, 10, 1), y = white_noise(b, 10, 1),
                            z = white_noise(c, 10, 1);
  EXPECT_EQ(x, y);
  EXPECT_NE(x, z);
}

}  // namespace
}  // namespace gaitlab
