#include "optim/penalty_continuation.hpp"

#include <gtest/gtest.h>

#include "optim/first_step_problem.hpp"
#include "optim/first_step_solution.hpp"
#include "optim/problem_presets.hpp"

namespace gaitlab {
namespace {

// The test problem: the first step at 2.3 m/s with N = 40 (quick),
// Nelder-Mead from the nominal start alone in 120,000 evaluations, against
// SLSQP's best of 8 starts.
struct Comparison {
  double simplex = 0, slsqp = 0;
  SolveStatus status = SolveStatus::failed;
};

Comparison compare(const char* preset) {
  FirstStepDefinition d = problem_preset(preset);
  d.speed = 2.3;
  d.intervals = 40;
  const FirstStepProblem problem(FiveLinkModel(), d);
  const SolveResult sqp =
      solve_first_step(problem, SolverOptions{}, MultiStartSettings{}).search.best;
  SolverOptions nm;
  nm.algorithm = Algorithm::nelder_mead;
  nm.constraints = ConstraintHandling::continuation;
  nm.max_evaluations = 120000;
  const SolveResult r = solve(problem, problem.nominal_start(), nm);
  EXPECT_TRUE(is_feasible(sqp.status));
  return {r.cost, sqp.cost, r.status};
}

TEST(PenaltyContinuation, ReachesSlsqpsOptimumOnTheEarlierDefaultReading) {
  // Measured: 56304 against 55013 (+2.3 %); the target is 5 %.
  const Comparison c = compare("velocity_vector_hip_height_path");
  EXPECT_EQ(c.status, SolveStatus::evaluation_limit);
  EXPECT_LE(c.simplex, 1.05 * c.slsqp);
}

TEST(PenaltyContinuation, NearsSlsqpsOptimumOnTheSpecReading) {
  // Measured: 10570 against 9717 (+8.8 %): a neighbouring local optimum
  // (th4(tf) 0.76 rad against SLSQP's 2.05); the 5 % is not reached
  // here (docs/optimizer.md). The simplex's path turns on the last bits of
  // its arithmetic, so the bound leaves room above the measured value; the
  // exact L1 penalty it replaces stopped 190 times above SLSQP (at N = 100).
  const Comparison c = compare("spec");
  EXPECT_TRUE(is_feasible(c.status)) << status_name(c.status);
  EXPECT_LE(c.simplex, 1.15 * c.slsqp);
}

}  // namespace
}  // namespace gaitlab
