#include "signal/differentiation.hpp"

#include <gtest/gtest.h>

#include <random>

#include <cmath>
#include <numbers>

#include "signal/noise.hpp"

namespace gaitlab {
namespace {

// p(t) = c0 + c1 t + c2 t^2 + c3 t^3 sampled at t = i h.
struct Poly {
  double c0, c1, c2, c3;
  double at(double t) const { return c0 + t * (c1 + t * (c2 + t * c3)); }
  double rate(double t) const { return c1 + t * (2 * c2 + 3 * c3 * t); }
  double acceleration(double t) const { return 2 * c2 + 6 * c3 * t; }
};

std::vector<double> samples(const Poly& p, int n, double h) {
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = p.at(i * h);
  return x;
}

void expect_exact(const Derivatives& d, const Poly& p, double h, const char* what) {
  // Roundoff: second differences divide by h^2 = 1e-4, so eps |x| / h^2 ~ 1e-11.
  for (std::size_t i = 0; i < d.rate.size(); ++i) {
    const double t = i * h;
    EXPECT_NEAR(d.value[i], p.at(t), 1e-12) << what << " at " << i;
    EXPECT_NEAR(d.rate[i], p.rate(t), 1e-9) << what << " at " << i;
    EXPECT_NEAR(d.acceleration[i], p.acceleration(t), 1e-7) << what << " at " << i;
  }
}

TEST(Differentiation, CentralDifferencesAreExactOnQuadratics) {
  const Poly p{0.5, -1.2, 3.4, 0};
  const double h = 0.01;
  expect_exact(Differentiator(121, h, Differentiation::central, {})(samples(p, 121, h)), p, h,
               "central");
}

TEST(Differentiation, SavitzkyGolayOfOrderThreeIsExactOnCubics) {
  const Poly p{0.5, -1.2, 3.4, -2.1};
  const double h = 0.01;
  expect_exact(Differentiator(121, h, Differentiation::savitzky_golay, {})(samples(p, 121, h)), p,
               h, "savgol");
}

TEST(Differentiation, SmoothingSplineReproducesLines) {
  // Lines are in the penalty's null space: whatever lambda GCV picks, the
  // spline is the line itself.
  const Poly p{0.5, -1.2, 0, 0};
  const double h = 0.01;
  expect_exact(Differentiator(121, h, Differentiation::spline, {})(samples(p, 121, h)), p, h,
               "spline");
}

TEST(Differentiation, ButterworthThenDifferencesIsExactOnLines) {
  const Poly p{0.5, -1.2, 0, 0};
  const double h = 0.01;
  expect_exact(Differentiator(121, h, Differentiation::butterworth, {})(samples(p, 121, h)), p, h,
               "butterworth");
}

TEST(Differentiation, SmoothingMethodsBeatRawDifferencesOnNoisyData) {
  // sin(2 pi t) at 100 Hz plus 0.5 deg-like noise (sigma = 0.01): central
  // differences amplify noise by sqrt(6)/h^2 in the acceleration (~2.4e2 *
  // sigma / h^2 ~ 245); each smoothing method must do at least 5 times
  // better in RMS acceleration error.
  const int n = 201;
  const double h = 0.01, w = 2 * std::numbers::pi;
  Rng rng = seeded_rng(7, {1});
  const std::vector<double> noise = white_noise(rng, n, 0.01);
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = std::sin(w * i * h) + noise[i];
  const auto rms_acceleration_error = [&](Differentiation m) {
    const Derivatives d = Differentiator(n, h, m, {})(x);
    double sum = 0;
    for (int i = 10; i < n - 10; ++i)
      sum += std::pow(d.acceleration[i] + w * w * std::sin(w * i * h), 2);
    return std::sqrt(sum / (n - 20));
  };
  const double raw = rms_acceleration_error(Differentiation::central);
  EXPECT_GT(raw, 100);
  for (Differentiation m :
       {Differentiation::butterworth, Differentiation::savitzky_golay, Differentiation::spline}) {
    EXPECT_LT(rms_acceleration_error(m), raw / 5) << differentiation_name(m);
  }
}

TEST(Differentiation, TheEndExtensionJoinsTheDataWithoutAStep) {
  // The extension's quadratic passes through each end sample, so the
  // extended signal meets the data there exactly; on a quadratic it is the
  // quadratic itself (exact to roundoff), so slope and curvature carry on.
  std::vector<double> x;
  for (int i = 0; i < 40; ++i) x.push_back(0.3 + 0.02 * i - 0.001 * i * i);
  const std::vector<double> e = extend_quadratically(x, 10, 5);
  ASSERT_EQ(e.size(), x.size() + 10);
  EXPECT_EQ(e[5], x.front());
  EXPECT_EQ(e[5 + 39], x.back());
  for (int k = -5; k < 45; ++k) {
    const double exact = 0.3 + 0.02 * k - 0.001 * k * k;
    EXPECT_NEAR(e[k + 5], exact, 1e-12) << "k = " << k;
  }
  // On noisy data too the extension starts from the end sample itself (a
  // free least-squares quadratic would miss it by ~sigma, the step the
  // filter then saw at the junction).
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<double> noisy = x;
  for (double& v : noisy) v += noise(rng);
  const std::vector<double> n = extend_quadratically(noisy, 10, 3);
  EXPECT_EQ(n[3], noisy.front());
  EXPECT_EQ(n[n.size() - 4], noisy.back());
  // The extension leaves along the fitted slope: one step out it is within
  // a few sigma of the end sample, not the noise-free trend's offset.
  EXPECT_NEAR(n[2], noisy.front() - 0.02, 5 * 0.01);
}

TEST(Differentiation, AnglesDifferentiateTheSameOnEveryThreadCount) {
  const int n = 501;
  const double h = 0.001;
  std::vector<Vector5> q(n);
  for (int i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < 5; ++j) q[i](j) = std::sin((j + 1) * 7.0 * i * h) + 0.1 * j;
  }
  for (Differentiation method : {Differentiation::butterworth, Differentiation::spline}) {
    const Differentiator differentiate(n, h, method, {});
    const AngleDerivatives one = differentiate_angles(differentiate, q, 1e-6, 1);
    for (unsigned threads : {2u, 5u, 0u}) {
      const AngleDerivatives many = differentiate_angles(differentiate, q, 1e-6, threads);
      EXPECT_EQ(many.q, one.q) << threads;  // exact: each joint is the same arithmetic
      EXPECT_EQ(many.qd, one.qd) << threads;
      EXPECT_EQ(many.qdd, one.qdd) << threads;
    }
  }
}

TEST(Differentiation, RefusesSettingsTheGridCannotSupport) {
  DifferentiationSettings s;
  s.savgol_window = 10;
  EXPECT_THROW(Differentiator(100, 0.01, Differentiation::savitzky_golay, s),
               std::invalid_argument);
  s = {};
  s.cutoff = 80;
  EXPECT_THROW(Differentiator(100, 0.01, Differentiation::butterworth, s), std::invalid_argument);
  EXPECT_THROW(Differentiator(3, 0.01, Differentiation::central, {}), std::invalid_argument);
  EXPECT_THROW(parse_differentiation("wavelet"), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab
