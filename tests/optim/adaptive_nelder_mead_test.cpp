#include "optim/adaptive_nelder_mead.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace gaitlab {
namespace {

TEST(AdaptiveNelderMead, FindsTheRosenbrockValley) {
  const auto rosenbrock = [](std::span<const double> x) {
    return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2);
  };
  const std::vector<double> start{-1.2, 1.0}, edges{0.1, 0.1};
  SimplexSettings s;
  s.max_evaluations = 5000;
  const SimplexResult r = adaptive_nelder_mead(rosenbrock, start, edges, s);
  EXPECT_TRUE(r.converged);
  // The simplex stops at a size of 1e-9; the valley floor is flat to second
  // order, so x is good to about the square root of the value tolerance.
  EXPECT_NEAR(r.x[0], 1.0, 1e-5);
  EXPECT_NEAR(r.x[1], 1.0, 1e-5);
  EXPECT_LT(r.value, 1e-10);
}

TEST(AdaptiveNelderMead, ConvergesInThirtyDimensions) {
  // A quadratic with curvatures 1 .. 100 around c, in the first step's
  // dimension: the simplex must not flatten before it gets there.
  constexpr int n = 30;
  const auto f = [](std::span<const double> x) {
    double v = 0;
    for (int i = 0; i < n; ++i) v += (1 + 99.0 * i / (n - 1)) * std::pow(x[i] - 0.1 * i, 2);
    return v;
  };
  const std::vector<double> start(n, 0.0), edges(n, 0.5);
  SimplexSettings s;
  s.max_evaluations = 200000;
  const SimplexResult r = adaptive_nelder_mead(f, start, edges, s);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.value, 1e-8);
  EXPECT_LE(r.evaluations, s.max_evaluations + n + 1);
}

TEST(AdaptiveNelderMead, KeepsItsBudgetAndTreatsNanAsWorst) {
  long calls = 0;
  const auto f = [&](std::span<const double> x) {
    ++calls;
    return x[0] > 0.5 ? std::numeric_limits<double>::quiet_NaN() : (x[0] - 0.4) * (x[0] - 0.4);
  };
  SimplexSettings s;
  s.max_evaluations = 40;
  const std::vector<double> start{0.0}, edges{1.0};  // its second vertex is NaN
  const SimplexResult r = adaptive_nelder_mead(f, start, edges, s);
  EXPECT_EQ(r.evaluations, calls);
  // An iteration takes at most n + 2 = 3 evaluations past the check.
  EXPECT_LE(r.evaluations, s.max_evaluations + 2);
  EXPECT_LE(r.x[0], 0.5);
  EXPECT_NEAR(r.x[0], 0.4, 0.05);
}

TEST(AdaptiveNelderMead, RefusesAnEmptyOrMismatchedSimplex) {
  const auto f = [](std::span<const double>) { return 0.0; };
  EXPECT_THROW(adaptive_nelder_mead(f, std::vector<double>{}, std::vector<double>{}, {}),
               std::invalid_argument);
  EXPECT_THROW(adaptive_nelder_mead(f, std::vector<double>{1, 2}, std::vector<double>{1}, {}),
               std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab
