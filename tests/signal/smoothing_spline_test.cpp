#include "signal/smoothing_spline.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "signal/dense_smoothing_spline.hpp"
#include "support/compare.hpp"

namespace gaitlab {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kTwoPi = 2 * std::numbers::pi;

Eigen::Map<const Eigen::VectorXd> as_vector(const std::vector<double>& v) {
  return {v.data(), static_cast<Eigen::Index>(v.size())};
}

int order_m(SplineOrder order) { return static_cast<int>(order); }

SmoothingSplineSettings with(SplineOrder order, SplineCriterion criterion, double lambda = 0,
                             double variance = 0) {
  SmoothingSplineSettings s;
  s.order = order;
  s.criterion = criterion;
  s.lambda = lambda;
  s.noise_variance = variance;
  return s;
}

// A gait-like angle: three harmonics of a 1 Hz stride.
struct Harmonics {
  double value(double t) const {
    return 0.5 * std::sin(kTwoPi * t + 0.3) + 0.2 * std::sin(2 * kTwoPi * t + 1) +
           0.05 * std::sin(5 * kTwoPi * t + 2);
  }
  double acceleration(double t) const {
    return -kTwoPi * kTwoPi *
           (0.5 * std::sin(kTwoPi * t + 0.3) + 0.8 * std::sin(2 * kTwoPi * t + 1) +
            1.25 * std::sin(5 * kTwoPi * t + 2));
  }
};

// Samples of the harmonics at spacing h plus N(0, sigma^2) noise.
std::vector<double> noisy_harmonics(int n, double h, double sigma, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, sigma);
  std::vector<double> y(n);
  for (int k = 0; k < n; ++k) y[k] = Harmonics{}.value(k * h) + normal(rng);
  return y;
}

// Smallest eigenvalue of G's symbol (cos-series of the B-spline Gram band at
// w = pi): 1/3 cubic, 2/15 quintic; its largest is 1 (w = 0).
double gram_floor(SplineOrder order) { return order == SplineOrder::cubic ? 1.0 / 3 : 2.0 / 15; }

// Roundoff bound for a fit at lambda (index units) on data of size |y|: B =
// G + lambda D D^T has condition number at most (1 + lambda 4^m) / gram
// floor (D D^T's symbol lies in [0, 4^m]); a backward-stable banded solve
// errs by about eps cond |y| in w and f. The long-double oracle (eps 1e-19,
// but normal equations) stays well below that up to lambda = 1e5, the
// largest compared. The factor 10 covers the stencils' sums; the errors
// measured are 10 to 1000 times below the bound.
double roundoff(SplineOrder order, double lambda, double size) {
  return 10 * kEps * (1 + lambda * std::pow(4.0, order_m(order))) / gram_floor(order) * size;
}

// The fit and the dense oracle at the lambda the fit used (index units, h =
// 1), compared with the roundoff bound: values; rates (first differences,
// twice the bound); accelerations (second differences and the quintic's
// tridiagonal solve, eight times); tr A (n times). |y - f|^2 and n - tr A
// then carry relative errors of 2 tol / rms(y - f) and n tol / (n - tr A),
// and so do the residual variance and GCV (twice the latter). The
// known-variance criterion is compared through its terms.
void expect_matches_oracle(const SmoothingSplineFit& fit, const std::vector<double>& y,
                           SplineOrder order, SplineCriterion criterion, double variance,
                           const std::string& what) {
  const int n = static_cast<int>(y.size());
  const test::DenseSmoothingSpline dense(n, order_m(order));
  const test::DenseSplineFit oracle = dense(as_vector(y), fit.lambda);
  const double size = as_vector(y).lpNorm<Eigen::Infinity>();
  const double tol = roundoff(order, fit.lambda, size);
  EXPECT_TRUE(test::matrices_near(as_vector(fit.value), oracle.value, tol)) << what;
  EXPECT_TRUE(test::matrices_near(as_vector(fit.rate), oracle.rate, 2 * tol)) << what;
  EXPECT_TRUE(test::matrices_near(as_vector(fit.acceleration), oracle.acceleration, 8 * tol))
      << what;
  const double trace_tol = n * tol / size;
  EXPECT_NEAR(fit.effective_dof, oracle.trace, trace_tol) << what;
  const double residual_rel = 2 * tol / std::sqrt(oracle.residual_square / n);
  const double dof_rel = trace_tol / (n - oracle.trace);
  const double residual_variance = oracle.residual_square / (n - oracle.trace);
  EXPECT_NEAR(fit.residual_variance, residual_variance,
              (residual_rel + dof_rel) * residual_variance)
      << what;
  if (criterion == SplineCriterion::known_variance) {
    const double mse = oracle.mse_estimate(variance);
    EXPECT_NEAR(fit.criterion, mse,
                residual_rel * oracle.residual_square / n + 2 * variance * trace_tol / n)
        << what;
  } else {
    EXPECT_NEAR(fit.criterion, oracle.gcv, (residual_rel + 2 * dof_rel) * oracle.gcv) << what;
  }
}

TEST(SmoothingSpline, MatchesTheDenseOracleAtFixedLambdas) {
  // Near-interpolation to near-polynomial for these lengths (the polynomial
  // end is lambda ~ 1e3 ((n - 1) / c)^(2m), c = 4.7 cubic, 6.3 quintic);
  // above 1e5 the oracle's normal equations, not the banded solve, would
  // limit the comparison.
  std::mt19937_64 rng(20240601);
  for (SplineOrder order : {SplineOrder::cubic, SplineOrder::quintic}) {
    for (int n : {20, 41, 60}) {
      std::normal_distribution<double> normal(0.0, 0.1);
      std::vector<double> y(n);
      for (int k = 0; k < n; ++k) y[k] = std::sin(0.3 * k) + normal(rng);
      for (double lambda : {1e-3, 1e-1, 1e1, 1e3, 1e5}) {
        const SmoothingSplineFit fit =
            SmoothingSpline(n, 1.0, with(order, SplineCriterion::fixed, lambda))(y);
        const std::string what = spline_order_name(order) + ", n = " + std::to_string(n) +
                                 ", lambda = " + std::to_string(lambda);
        EXPECT_NEAR(fit.lambda, lambda, 1e-9 * lambda) << what;  // rounded to 32 bits
        expect_matches_oracle(fit, y, order, SplineCriterion::fixed, 0, what);
        EXPECT_EQ(fit.evaluations, 1);
      }
    }
  }
}

// The oracle's criterion near its minimum over the search range: a scan at
// 0.25 decade finds the basin, one at 0.01 decade within half a decade of
// its best point the minimum and the curvature there.
struct Scan {
  double best = std::numeric_limits<double>::infinity();
  double curvature = 0;  // the largest relative d^2/d(log10 lambda)^2 near the best
};

// The fine part: criterion(x) at log10 lambda = x (time units) within half
// a decade of centre, inside [lo, hi].
template <typename Criterion>
Scan scan_near(double centre, double lo, double hi, Criterion&& criterion) {
  const double step = 0.01;
  std::vector<double> values;
  for (double x = std::max(lo, centre - 0.5); x <= std::min(hi, centre + 0.5); x += step) {
    values.push_back(criterion(x));
  }
  Scan scan;
  const auto best = std::min_element(values.begin(), values.end());
  scan.best = *best;
  const int k0 = static_cast<int>(best - values.begin());
  const int last = static_cast<int>(values.size()) - 1;
  for (int k = std::max(k0 - 10, 1); k <= std::min(k0 + 10, last - 1); ++k) {
    const double second = (values[k - 1] - 2 * values[k] + values[k + 1]) / (step * step);
    scan.curvature = std::max(scan.curvature, std::abs(second) / scan.best);
  }
  return scan;
}

template <typename Criterion>
Scan scan_criterion(const SmoothingSpline& spline, const std::vector<double>& y,
                    Criterion&& criterion) {
  const test::DenseSmoothingSpline dense(spline.size(), order_m(spline.settings().order));
  const auto at = [&](double x) { return criterion(dense(as_vector(y), std::pow(10.0, x))); };
  const double lo = std::log10(spline.min_lambda()), hi = std::log10(spline.max_lambda());
  double coarse = lo, coarse_value = at(lo);
  for (double x = lo + 0.25; x <= hi; x += 0.25) {
    if (const double v = at(x); v < coarse_value) std::tie(coarse, coarse_value) = std::pair(x, v);
  }
  return scan_near(coarse, lo, hi, at);
}

// The search puts lambda within 2 x 0.02 decade of the minimiser (the search
// tolerance: Brent's method stops with it bracketed that closely; the
// interpolation on a short record's fine grid lands within 0.015 decade),
// so the chosen criterion exceeds the minimum by at most curvature / 2 x
// 0.04^2, relative; on top, roundoff (1e-9).
double search_excess(const Scan& scan) { return 0.5 * scan.curvature * 0.04 * 0.04 + 1e-9; }

TEST(SmoothingSpline, GcvChoiceMatchesTheDenseOracle) {
  // Noise 0.02 on a signal of range ~1.4: the minimum is well inside the range.
  std::mt19937_64 rng(7);
  for (SplineOrder order : {SplineOrder::cubic, SplineOrder::quintic}) {
    for (int n : {41, 60}) {
      const std::vector<double> y = noisy_harmonics(n, 0.02, 0.02, rng);
      const SmoothingSpline spline(n, 1.0, with(order, SplineCriterion::gcv));
      const SmoothingSplineFit fit = spline(y);
      const std::string what = spline_order_name(order) + ", n = " + std::to_string(n);
      expect_matches_oracle(fit, y, order, SplineCriterion::gcv, 0, what);
      const Scan scan =
          scan_criterion(spline, y, [](const test::DenseSplineFit& d) { return d.gcv; });
      EXPECT_LE(fit.criterion, scan.best * (1 + search_excess(scan))) << what;
      EXPECT_LE(fit.factorizations, 1) << what;  // the cached fine grid, interpolated
      EXPECT_GT(fit.lambda, 10 * spline.min_lambda()) << what;
      EXPECT_LT(fit.lambda, spline.max_lambda() / 10) << what;
    }
  }
}

TEST(SmoothingSpline, KnownVarianceChoiceMatchesTheDenseOracle) {
  std::mt19937_64 rng(8);
  const double sigma = 0.02;
  for (SplineOrder order : {SplineOrder::cubic, SplineOrder::quintic}) {
    for (int n : {41, 60}) {
      const std::vector<double> y = noisy_harmonics(n, 0.02, sigma, rng);
      const SmoothingSpline spline(n, 1.0,
                                   with(order, SplineCriterion::known_variance, 0, sigma * sigma));
      const SmoothingSplineFit fit = spline(y);
      const std::string what = spline_order_name(order) + ", n = " + std::to_string(n);
      expect_matches_oracle(fit, y, order, SplineCriterion::known_variance, sigma * sigma, what);
      const Scan scan = scan_criterion(
          spline, y, [&](const test::DenseSplineFit& d) { return d.mse_estimate(sigma * sigma); });
      EXPECT_LE(fit.criterion, scan.best * (1 + search_excess(scan))) << what;
      EXPECT_LE(fit.factorizations, 1) << what;
    }
  }
}

TEST(SmoothingSpline, TheSearchFindsTheMinimumOnEveryKindOfGrid) {
  // Against a fine scan of the criterion made of fixed-lambda fits (banded,
  // checked against the dense oracle above), within half a decade of the
  // chosen lambda. The lengths reach each kind of grid (smoothing_spline.cpp,
  // make_search): 150 samples, the fine grid cached and interpolated, one
  // factorisation at most; 600, part of it cached, then Brent's method;
  // 6000, the coarse grid cached; 40,000, nothing cached (quintic, GCV only,
  // to keep the test short).
  const double h = 0.01, sigma = 0.01;
  for (SplineOrder order : {SplineOrder::cubic, SplineOrder::quintic}) {
    for (SplineCriterion criterion : {SplineCriterion::gcv, SplineCriterion::known_variance}) {
      for (int n : {150, 600, 6000, 40000}) {
        if (n == 40000 && (order == SplineOrder::cubic || criterion != SplineCriterion::gcv)) {
          continue;
        }
        std::mt19937_64 rng(static_cast<std::uint64_t>(n) + 10 * order_m(order));
        const std::vector<double> y = noisy_harmonics(n, h, sigma, rng);
        const double variance = sigma * sigma;
        const SmoothingSpline spline(n, h, with(order, criterion, 0, variance));
        const SmoothingSplineFit fit = spline(y);
        const auto at = [&](double x) {
          const SmoothingSplineFit f =
              SmoothingSpline(n, h, with(order, SplineCriterion::fixed, std::pow(10.0, x)))(y);
          if (criterion == SplineCriterion::gcv) return f.criterion;
          const double residual_square = f.residual_variance * (n - f.effective_dof);
          return residual_square / n - 2 * variance * (n - f.effective_dof) / n + variance;
        };
        const Scan scan = scan_near(std::log10(fit.lambda), std::log10(spline.min_lambda()),
                                    std::log10(spline.max_lambda()), at);
        const std::string what = spline_order_name(order) + ", " +
                                 spline_criterion_name(criterion) + ", n = " + std::to_string(n);
        EXPECT_LE(fit.criterion, scan.best * (1 + search_excess(scan))) << what;
        EXPECT_LE(fit.evaluations, 24) << what;
        if (n == 150) {
          EXPECT_LE(fit.factorizations, 1) << what;
        }
      }
    }
  }
}

// Polynomials below degree m are the penalty's null space: f = y and the
// exact derivatives, whatever lambda. What roundoff leaves: D y is exactly 0
// in exact arithmetic and about 8 eps |y| in floating point; (I - A) = lambda
// D^T B^-1 D maps it with a gain of at most sqrt(lambda / gram floor) / 2
// (the largest of lambda s / (g + lambda s^2) over D's singular values s),
// and w = B^-1 D y by at most 1 / gram floor. So per sample (index units):
// values within 8 eps |y| (1 + sqrt(lambda / g)), twice that for the rates,
// eight times for the accelerations; and a factor 10 for the sums on the way.
// (A worst case: the errors measured are below 1 % of it.)
void expect_null_space_exact(const SmoothingSplineFit& fit, const std::vector<double>& y, double c1,
                             double c2, double h, SplineOrder order, const std::string& what) {
  const double size = as_vector(y).lpNorm<Eigen::Infinity>();
  const double lambda = fit.lambda / std::pow(h, 2 * order_m(order) - 1);
  const double tol = 80 * kEps * size * (1 + std::sqrt(lambda / gram_floor(order)));
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double t = k * h;
    ASSERT_NEAR(fit.value[k], y[k], tol) << what << " at " << k;
    ASSERT_NEAR(fit.rate[k], c1 + 2 * c2 * t, 2 * tol / h) << what << " at " << k;
    ASSERT_NEAR(fit.acceleration[k], 2 * c2, 8 * tol / (h * h)) << what << " at " << k;
  }
}

TEST(SmoothingSpline, ReproducesItsNullSpaceExactly) {
  const int n = 101;
  const double h = 0.01, c0 = 0.5, c1 = -1.2;
  for (SplineOrder order : {SplineOrder::cubic, SplineOrder::quintic}) {
    const double c2 = order == SplineOrder::quintic ? 3.4 : 0;  // a line, or a quadratic
    std::vector<double> y(n);
    for (int k = 0; k < n; ++k) y[k] = c0 + k * h * (c1 + k * h * c2);
    const double time_scale = std::pow(h, 2 * order_m(order) - 1);
    for (double lambda : {1e-4, 1e-1, 1e2, 1e5, 1e8, 1e10}) {
      const SmoothingSplineFit fit =
          SmoothingSpline(n, h, with(order, SplineCriterion::fixed, lambda * time_scale))(y);
      expect_null_space_exact(fit, y, c1, c2, h, order,
                              spline_order_name(order) + ", lambda " + std::to_string(lambda));
    }
    // The criteria see only roundoff here; whatever lambda they pick.
    expect_null_space_exact(SmoothingSpline(n, h, with(order, SplineCriterion::gcv))(y), y, c1, c2,
                            h, order, spline_order_name(order) + ", gcv");
    expect_null_space_exact(
        SmoothingSpline(n, h, with(order, SplineCriterion::known_variance, 0, 1e-6))(y), y, c1, c2,
        h, order, spline_order_name(order) + ", known variance");
  }
}

TEST(SmoothingSpline, KnownVarianceRecoversTheNoiseAndNearlyTheBestFit) {
  // y = g + e, e ~ N(0, sigma^2 I); R = I - A at the chosen lambda, whose
  // eigenvalues lie in [0, 1]. |y - f|^2 = |R g|^2 + 2 g^T R^2 e + e^T R^2 e
  // has mean |R g|^2 + sigma^2 tr R^2 and variance 2 sigma^4 tr R^4 + 4
  // sigma^2 |R^2 g|^2 <= 2 sigma^4 tr R^2 + 4 sigma^2 |R g|^2: a weighted
  // chi-square plus a Gaussian. tr R^2 = sum_k |R e_k|^2 and |R g|^2 come
  // from fits of the unit vectors and of g at that lambda. The residual
  // variance |y - f|^2 / tr R must then lie within four standard deviations
  // of its mean (the choice of lambda from the same data moves it by far
  // less: z-scores over 20 seeds spread like N(0, 1)).
  const int n = 1000;
  const double h = 0.01, sigma = 0.02, variance = sigma * sigma;
  for (std::uint64_t seed : {1, 2, 3}) {
    std::mt19937_64 rng(seed);
    const std::vector<double> y = noisy_harmonics(n, h, sigma, rng);
    const SmoothingSplineSettings settings =
        with(SplineOrder::quintic, SplineCriterion::known_variance, 0, variance);
    const SmoothingSplineFit fit = SmoothingSpline(n, h, settings)(y);
    const SmoothingSpline at_lambda(n, h,
                                    with(SplineOrder::quintic, SplineCriterion::fixed, fit.lambda));
    const auto residual_square = [&](const std::vector<double>& v) {
      const SmoothingSplineFit f = at_lambda(v);
      return f.residual_variance * (n - f.effective_dof);
    };
    double trace_r2 = 0;
    std::vector<double> unit(n, 0.0);
    for (int k = 0; k < n; ++k) {
      unit[k] = 1;
      trace_r2 += residual_square(unit);
      unit[k] = 0;
    }
    std::vector<double> clean(n);
    for (int k = 0; k < n; ++k) clean[k] = Harmonics{}.value(k * h);
    const double bias = residual_square(clean), nu = n - fit.effective_dof;
    const double mean = (bias + variance * trace_r2) / nu;
    const double sd = std::sqrt(2 * variance * variance * trace_r2 + 4 * variance * bias) / nu;
    EXPECT_NEAR(fit.residual_variance, mean, 4 * sd) << "seed " << seed;
    // The mean itself is within 5 % of sigma^2 here: tr(A - A^2) and |R g|^2
    // / sigma^2 are a few percent of nu.
    EXPECT_NEAR(mean / variance, 1, 0.05) << "seed " << seed;
    // The true error against the noise-free signal, against the best over a
    // grid of fixed lambdas (0.1 decade): the criterion estimates that error
    // without bias up to fluctuations of relative size ~ sqrt(tr A) / (n MSE
    // / sigma^2), small here; twice the best leaves room for them.
    const auto true_error = [&](const SmoothingSplineFit& f) {
      double sum = 0;
      for (int k = 0; k < n; ++k) sum += std::pow(f.value[k] - Harmonics{}.value(k * h), 2);
      return sum / n;
    };
    double best = std::numeric_limits<double>::infinity();
    for (double x = -12; x <= -4; x += 0.1) {
      const SmoothingSplineSettings fixed =
          with(SplineOrder::quintic, SplineCriterion::fixed, std::pow(10.0, x));
      best = std::min(best, true_error(SmoothingSpline(n, h, fixed)(y)));
    }
    EXPECT_LE(true_error(fit), 2 * best) << "seed " << seed;
  }
}

TEST(SmoothingSpline, QuinticBeatsCubicOnAccelerations) {
  // Harmonics at 100 Hz with 0.1 % to 1 % noise (of the ~1.4 range), GCV for
  // both. Away from the ends (the inner 80 %) the quintic's RMS acceleration
  // error was below the cubic's in 300 of 300 seeds at each noise level and
  // n = 150 or 500, the ratio never above 0.89: asserted for a few seeds.
  // At the ends the cubic's natural condition forces f'' = 0, whatever the
  // data; the quintic's (f''' = f'''' = 0) does not.
  const double h = 0.01;
  for (int n : {150, 500}) {
    for (double noise : {0.0014, 0.007, 0.014}) {
      for (std::uint64_t seed : {1, 2, 3}) {
        std::mt19937_64 rng(seed);
        const std::vector<double> y = noisy_harmonics(n, h, noise, rng);
        double error[2] = {0, 0};
        for (SplineOrder order : {SplineOrder::cubic, SplineOrder::quintic}) {
          const SmoothingSplineFit fit =
              SmoothingSpline(n, h, with(order, SplineCriterion::gcv))(y);
          for (int k = n / 10; k < n - n / 10; ++k) {
            error[order_m(order) - 2] +=
                std::pow(fit.acceleration[k] - Harmonics{}.acceleration(k * h), 2);
          }
          if (order == SplineOrder::cubic) {
            EXPECT_EQ(fit.acceleration.front(), 0);
            EXPECT_EQ(fit.acceleration.back(), 0);
          } else {
            EXPECT_NE(fit.acceleration.front(), 0);
          }
        }
        EXPECT_LT(error[1], error[0]) << "n " << n << ", noise " << noise << ", seed " << seed;
      }
    }
  }
}

TEST(SmoothingSpline, ALongRecordAgreesWithAWindowOfIt) {
  // 48,000 samples (8 min at 100 Hz), GCV. The fit's interior depends on
  // the data within a few kernel widths only (the equivalent kernel decays
  // like exp(-|u| lambda^(-1/2m) sin(pi / 2m)) in index units), so a
  // 2,000-sample window fitted at the same lambda agrees with the long fit
  // 500 samples from the window's edges to roundoff: no error grows with the
  // length. And the same lambda returns a quadratic of that length.
  const int n = 48000, window = 2000, start = 30000, margin = 500;
  const double h = 0.01;
  std::mt19937_64 rng(5);
  const std::vector<double> y = noisy_harmonics(n, h, 0.007, rng);
  const SmoothingSplineFit fit =
      SmoothingSpline(n, h, with(SplineOrder::quintic, SplineCriterion::gcv))(y);
  EXPECT_LE(fit.evaluations, 20);
  for (const auto* v : {&fit.value, &fit.rate, &fit.acceleration}) {
    EXPECT_TRUE(std::all_of(v->begin(), v->end(), [](double x) { return std::isfinite(x); }));
  }
  // The kernel's decay length lambda^(1/6) / sin(pi / 6) samples must be
  // well inside the margin: 36 decay lengths take it below 1e-15.
  const double decay = std::pow(fit.lambda / std::pow(h, 5), 1.0 / 6) / 0.5;
  ASSERT_LT(36 * decay, margin);
  const std::vector<double> part(y.begin() + start, y.begin() + start + window);
  const SmoothingSplineFit local = SmoothingSpline(
      window, h, with(SplineOrder::quintic, SplineCriterion::fixed, fit.lambda))(part);
  const auto slice = [&](const std::vector<double>& v, int from) {
    return as_vector(v).segment(from, window - 2 * margin);
  };
  // Each fit within the roundoff bound, in time units as in the oracle test.
  const double tol = 2 * roundoff(SplineOrder::quintic, fit.lambda / std::pow(h, 5), 1.0);
  EXPECT_TRUE(
      test::matrices_near(slice(fit.value, start + margin), slice(local.value, margin), tol));
  EXPECT_TRUE(
      test::matrices_near(slice(fit.rate, start + margin), slice(local.rate, margin), 2 * tol / h));
  EXPECT_TRUE(test::matrices_near(slice(fit.acceleration, start + margin),
                                  slice(local.acceleration, margin), 8 * tol / (h * h)));
  std::vector<double> quadratic(n);
  for (int k = 0; k < n; ++k) quadratic[k] = 0.5 + k * h * (-0.02 + k * h * 0.003);
  const SmoothingSplineFit exact = SmoothingSpline(
      n, h, with(SplineOrder::quintic, SplineCriterion::fixed, fit.lambda))(quadratic);
  expect_null_space_exact(exact, quadratic, -0.02, 0.003, h, SplineOrder::quintic,
                          "long quadratic");
}

TEST(SmoothingSpline, TimeUnitsScaleAsDerived) {
  // u = t / h: rates scale by 1/h, accelerations by 1/h^2, lambda by
  // h^(2m-1). GCV does not depend on the units, so it picks the same index
  // lambda; both fits then run the same arithmetic in index units, and only
  // the conversions' roundings (a few eps) separate them.
  const int n = 80;
  std::mt19937_64 rng(3);
  const std::vector<double> y = noisy_harmonics(n, 0.01, 0.01, rng);
  for (SplineOrder order : {SplineOrder::cubic, SplineOrder::quintic}) {
    const double h = 0.004, scale = std::pow(h, 2 * order_m(order) - 1);
    const SmoothingSplineFit index = SmoothingSpline(n, 1.0, with(order, SplineCriterion::gcv))(y);
    const SmoothingSplineFit time = SmoothingSpline(n, h, with(order, SplineCriterion::gcv))(y);
    EXPECT_NEAR(time.lambda, index.lambda * scale, 8 * kEps * time.lambda);
    EXPECT_NEAR(time.effective_dof, index.effective_dof, 8 * kEps * n);
    const auto scaled = [](const std::vector<double>& v, double factor) {
      return Eigen::VectorXd(as_vector(v) * factor);
    };
    const double tol = 8 * kEps * as_vector(y).lpNorm<Eigen::Infinity>();
    EXPECT_TRUE(test::matrices_near(as_vector(time.value), as_vector(index.value), tol));
    EXPECT_TRUE(test::matrices_near(scaled(time.rate, h), as_vector(index.rate), tol));
    EXPECT_TRUE(
        test::matrices_near(scaled(time.acceleration, h * h), as_vector(index.acceleration), tol));
  }
}

TEST(SmoothingSpline, NoiseFreeDataInterpolates) {
  // Known variance 0: lambda = 0, the natural interpolating spline (f = y).
  // GCV on noise-free smooth samples runs to its lower end, which the search
  // returns; there every mode shrinks by under 1e-3 (lambda times K's
  // largest eigenvalue), so its accelerations agree with the interpolating
  // spline's to ~1e-3 of their size.
  const int n = 60;
  const double h = 0.01;
  std::vector<double> y(n);
  for (int k = 0; k < n; ++k) y[k] = Harmonics{}.value(k * h);
  for (SplineOrder order : {SplineOrder::cubic, SplineOrder::quintic}) {
    const SmoothingSpline spline(n, h, with(order, SplineCriterion::known_variance, 0, 1));
    const SmoothingSplineFit fit = spline.fit(y, 0);
    EXPECT_EQ(fit.lambda, 0);
    EXPECT_EQ(fit.effective_dof, n);
    EXPECT_EQ(fit.criterion, 0);
    EXPECT_TRUE(test::matrices_near(as_vector(fit.value), as_vector(y), 0.0));
    const SmoothingSpline gcv_spline(n, h, with(order, SplineCriterion::gcv));
    const SmoothingSplineFit gcv = gcv_spline(y);
    EXPECT_NEAR(gcv.lambda, gcv_spline.min_lambda(), 1e-9 * gcv.lambda);
    EXPECT_TRUE(test::matrices_near(as_vector(gcv.acceleration), as_vector(fit.acceleration),
                                    1e-3 * as_vector(fit.acceleration).lpNorm<Eigen::Infinity>()));
  }
}

TEST(SmoothingSpline, RefusesWhatItCannotFit) {
  using S = SplineCriterion;
  EXPECT_THROW(SmoothingSpline(2, 0.01, with(SplineOrder::cubic, S::gcv)), std::invalid_argument);
  EXPECT_THROW(SmoothingSpline(3, 0.01, with(SplineOrder::quintic, S::gcv)), std::invalid_argument);
  EXPECT_NO_THROW(SmoothingSpline(4, 0.01, with(SplineOrder::quintic, S::gcv)));
  for (double h : {0.0, -0.01, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THROW(SmoothingSpline(50, h, {}), std::invalid_argument) << h;
  }
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(SmoothingSpline(50, 0.01, with(SplineOrder::quintic, S::known_variance, 0, bad)),
                 std::invalid_argument)
        << bad;
    EXPECT_THROW(SmoothingSpline(50, 0.01, with(SplineOrder::quintic, S::fixed, bad)),
                 std::invalid_argument)
        << bad;
  }
  const SmoothingSpline spline(50, 0.01, with(SplineOrder::quintic, S::known_variance, 0, 1));
  std::vector<double> y(50, 1.0);
  EXPECT_THROW(spline.fit(y, -1), std::invalid_argument);
  EXPECT_THROW(spline(std::vector<double>(49, 1.0)), std::invalid_argument);
  y[17] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(spline(y), std::invalid_argument);
  y[17] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(spline(y), std::invalid_argument);
}

TEST(SmoothingSpline, NamesRoundTrip) {
  for (SplineOrder o : {SplineOrder::cubic, SplineOrder::quintic}) {
    EXPECT_EQ(parse_spline_order(spline_order_name(o)), o);
  }
  for (SplineCriterion c :
       {SplineCriterion::gcv, SplineCriterion::known_variance, SplineCriterion::fixed}) {
    EXPECT_EQ(parse_spline_criterion(spline_criterion_name(c)), c);
  }
  EXPECT_THROW(parse_spline_order("septic"), std::invalid_argument);
  EXPECT_THROW(parse_spline_criterion("aic"), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab
