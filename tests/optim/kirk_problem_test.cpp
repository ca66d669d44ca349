#include "optim/kirk_problem.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "optim/nlopt_solver.hpp"

namespace gaitlab {
namespace {

// Kirk's example (Nagurka & Yen 1990): the paper's parameterization, Simpson's
// rule and the NLopt layer must give J* = 16.7507 within 0.1 % for K >= 2.
TEST(KirkProblem, ReproducesTheAnalyticOptimumWithinATenthOfAPercent) {
  for (int K : {2, 3}) {
    for (Algorithm a : {Algorithm::slsqp, Algorithm::nelder_mead}) {
      const KirkProblem problem(K, 100);
      SolverOptions o;
      o.algorithm = a;
      o.max_evaluations = 100000;
      const SolveResult r = solve(problem, std::vector<double>(problem.dimension(), 0.0), o);
      EXPECT_EQ(r.status, SolveStatus::converged) << algorithm_name(a);
      EXPECT_NEAR(r.cost, kKirkOptimalCost, 1e-3 * kKirkOptimalCost)
          << "K = " << K << ", " << algorithm_name(a);
      // J >= J* up to the quadrature error and J*'s five printed digits.
      EXPECT_GT(r.cost, kKirkOptimalCost - 1e-4);
      // The control follows u*(t) = 7.2918 - 1.18696 e^t to 1 % of its range.
      for (double t : {0.0, 0.5, 1.0, 1.5, 2.0}) {
        EXPECT_NEAR(problem.control(r.x, t), 7.2918 - 1.18696 * std::exp(t), 0.08) << "t = " << t;
      }
    }
  }
}

TEST(KirkProblem, AnalyticGradientMatchesCentralDifferences) {
  // J is quadratic in x, so a central difference is exact up to roundoff.
  const KirkProblem problem(2, 100);
  const std::vector<double> x{1.0, -2.0, 0.3, -0.1, 0.2, 0.05};
  NlpEvaluation e, plus, minus;
  problem.evaluate(x, true, e);
  for (std::size_t j = 0; j < x.size(); ++j) {
    std::vector<double> xp = x, xm = x;
    xp[j] += 1e-3;
    xm[j] -= 1e-3;
    problem.evaluate(xp, false, plus);
    problem.evaluate(xm, false, minus);
    EXPECT_NEAR(e.cost_gradient[j], (plus.cost - minus.cost) / 2e-3, 1e-9 * (1 + e.cost));
  }
}

}  // namespace
}  // namespace gaitlab
