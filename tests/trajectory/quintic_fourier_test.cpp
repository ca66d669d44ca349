#include "trajectory/quintic_fourier.hpp"

#include <gtest/gtest.h>

#include <random>

namespace gaitlab {
namespace {

// Random boundary states and Fourier parts (seeded).
struct RandomPath {
  explicit RandomPath(std::uint64_t seed, int K) : rng(seed) {
    std::uniform_real_distribution<double> u(-1, 1);
    start = {u(rng), 3 * u(rng), 30 * u(rng)};
    end = {u(rng), 3 * u(rng), 30 * u(rng)};
    for (int k = 0; k < K; ++k) {
      cosine.push_back(0.3 * u(rng));
      sine.push_back(0.3 * u(rng));
    }
    duration = 0.4 + std::abs(u(rng));
  }
  std::mt19937_64 rng;
  BoundaryState start, end;
  std::vector<double> cosine, sine;
  double duration;
};

TEST(QuinticFourier, MeetsItsSixBoundaryConditionsForRandomFourierParts) {
  // The quintic absorbs the Fourier part's boundary values (paper eqs. 2-4),
  // so angle, rate and acceleration at both ends are exactly the given ones
  // up to roundoff of terms of size ~ (2 pi K)^2 |a| ~ 1e2.
  for (int K : {0, 1, 2, 5}) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const RandomPath r(seed, K);
      const QuinticFourier path(r.start, r.end, r.cosine, r.sine, r.duration);
      const BoundaryState a = path.at(0.0), b = path.at(r.duration);
      const double scale = 1e-12 / (r.duration * r.duration);
      EXPECT_NEAR(a.value, r.start.value, 1e-13);
      EXPECT_NEAR(a.rate, r.start.rate, 1e-12 / r.duration);
      EXPECT_NEAR(a.acceleration, r.start.acceleration, scale * 1e2);
      EXPECT_NEAR(b.value, r.end.value, 1e-13);
      EXPECT_NEAR(b.rate, r.end.rate, 1e-12 / r.duration);
      EXPECT_NEAR(b.acceleration, r.end.acceleration, scale * 1e2);
    }
  }
}

TEST(QuinticFourier, FourierTermsChangeTheInteriorOnly) {
  const RandomPath r(3, 2);
  const QuinticFourier with(r.start, r.end, r.cosine, r.sine, r.duration);
  const QuinticFourier without(r.start, r.end, {0, 0}, {0, 0}, r.duration);
  EXPECT_GT(std::abs(with.at(0.37 * r.duration).value - without.at(0.37 * r.duration).value), 1e-3);
}

TEST(QuinticFourier, DerivativesMatchFiniteDifferences) {
  // Central differences with h = 1e-5 s: truncation h^2/6 |x'''|, with
  // |x'''| up to ~1e4 for these paths, gives ~2e-7; roundoff eps |x| / h ~ 1e-11.
  const RandomPath r(7, 3);
  const QuinticFourier path(r.start, r.end, r.cosine, r.sine, r.duration);
  const double h = 1e-5;
  for (double f : {0.1, 0.33, 0.5, 0.91}) {
    const double t = f * r.duration;
    const BoundaryState s = path.at(t), plus = path.at(t + h), minus = path.at(t - h);
    EXPECT_NEAR(s.rate, (plus.value - minus.value) / (2 * h), 1e-6);
    EXPECT_NEAR(s.acceleration, (plus.rate - minus.rate) / (2 * h),
                1e-5 * (1 + std::abs(s.acceleration)));
  }
}

TEST(QuinticFourier, WithoutFourierTermsItIsTheQuinticThroughTheEnds) {
  // A quintic is fixed by six conditions: the ends of t^5 on [0, 1].
  const QuinticFourier path({0, 0, 0}, {1, 5, 20}, {}, {}, 1.0);
  for (double t : {0.2, 0.5, 0.8}) {
    EXPECT_NEAR(path.at(t).value, std::pow(t, 5), 1e-14);
    EXPECT_NEAR(path.at(t).acceleration, 20 * std::pow(t, 3), 1e-12);
  }
}

TEST(QuinticFourier, RefusesMismatchedTermsAndNonPositiveDuration) {
  EXPECT_THROW(QuinticFourier({}, {}, {1.0}, {}, 1.0), std::invalid_argument);
  EXPECT_THROW(QuinticFourier({}, {}, {}, {}, 0.0), std::invalid_argument);
  EXPECT_THROW(QuinticFourierBasis(-1), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab
