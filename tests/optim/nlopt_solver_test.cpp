#include "optim/nlopt_solver.hpp"

#include <gtest/gtest.h>

#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

// min (x - 1)^2 + (y - 2)^2 subject to x + y = 1 and, optionally, the
// contradictory x >= 1.5 and x <= 0.5. Solution of the feasible one: (0, 1).
class SmallProblem final : public NlpProblem {
 public:
  explicit SmallProblem(bool infeasible) : infeasible_(infeasible) {}
  std::size_t dimension() const override { return 2; }
  std::size_t equality_count() const override { return 1; }
  std::size_t inequality_count() const override { return infeasible_ ? 2 : 0; }
  const std::vector<double>& lower_bounds() const override { return lower_; }
  const std::vector<double>& upper_bounds() const override { return upper_; }
  const std::vector<std::string>& variable_names() const override { return names_; }
  double constraint_tolerance() const override { return 1e-6; }
  bool has_gradients() const override { return true; }
  void evaluate(std::span<const double> v, bool gradients, NlpEvaluation& e) const override {
    const double x = v[0], y = v[1];
    e.cost = (x - 1) * (x - 1) + (y - 2) * (y - 2);
    e.equality = {x + y - 1};
    e.inequality.clear();
    if (infeasible_) e.inequality = {1.5 - x, x - 0.5};
    if (!gradients) return;
    e.cost_gradient = {2 * (x - 1), 2 * (y - 2)};
    e.equality_jacobian = {1, 1};
    e.inequality_jacobian.clear();
    if (infeasible_) e.inequality_jacobian = {-1, 0, 1, 0};
  }

 private:
  bool infeasible_;
  std::vector<double> lower_{-3, -3}, upper_{3, 3};
  std::vector<std::string> names_{"x", "y"};
};

const Algorithm kAll[] = {Algorithm::nelder_mead, Algorithm::sbplx, Algorithm::cobyla,
                          Algorithm::slsqp};

TEST(NloptSolver, EveryAlgorithmSolvesAnEqualityConstrainedQuadratic) {
  const SmallProblem problem(false);
  for (Algorithm a : kAll) {
    for (ConstraintHandling c : {ConstraintHandling::penalty, ConstraintHandling::auglag}) {
      SolverOptions o;
      o.algorithm = a;
      o.constraints = c;
      o.restarts = 5;
      const std::vector<double> start{2.5, -2.5};
      const SolveResult r = solve(problem, start, o);
      const std::string what = algorithm_name(a) + "/" + constraint_handling_name(c);
      EXPECT_TRUE(is_feasible(r.status)) << what << ": " << status_name(r.status);
      // The exact penalty's minimizer is the constrained one; the simplex
      // stops within its tolerance of it.
      EXPECT_NEAR(r.x[0], 0.0, 1e-4) << what;
      EXPECT_NEAR(r.x[1], 1.0, 1e-4) << what;
      EXPECT_NEAR(r.cost, 2.0, 1e-4) << what;
      EXPECT_GT(r.evaluations, 0) << what;
    }
  }
}

TEST(NloptSolver, PenaltyContinuationSolvesTheQuadraticAndRefusesSbplx) {
  const SmallProblem problem(false);
  SolverOptions o;
  o.algorithm = Algorithm::nelder_mead;
  o.constraints = ConstraintHandling::continuation;
  const SolveResult r = solve(problem, std::vector<double>{2.5, -2.5}, o);
  EXPECT_TRUE(is_feasible(r.status)) << status_name(r.status);
  // The last weight, 1e8 against the cost scaled by its start value 22.5,
  // leaves h ~ lambda / (2 w) ~ 4e-10 (lambda ~ 0.09 on that scale); the
  // simplex stops within 1e-9 of the unit range (6): x good to ~1e-6.
  EXPECT_NEAR(r.x[0], 0.0, 1e-5);
  EXPECT_NEAR(r.x[1], 1.0, 1e-5);
  EXPECT_LT(r.violation, 1e-8);
  EXPECT_LE(r.evaluations, o.max_evaluations + 3);

  const SolveResult bad = solve(SmallProblem(true), std::vector<double>{0.0, 0.0}, o);
  EXPECT_EQ(bad.status, SolveStatus::infeasible);

  o.algorithm = Algorithm::sbplx;
  EXPECT_THROW(solve(problem, std::vector<double>{0.0, 0.0}, o), std::invalid_argument);
  EXPECT_EQ(parse_constraint_handling("continuation"), ConstraintHandling::continuation);
}

TEST(NloptSolver, AnInfeasibleProblemIsReportedInfeasibleByEveryAlgorithm) {
  const SmallProblem problem(true);
  for (Algorithm a : kAll) {
    SolverOptions o;
    o.algorithm = a;
    o.max_evaluations = 2000;
    const SolveResult r = solve(problem, std::vector<double>{0.0, 0.0}, o);
    EXPECT_EQ(r.status, SolveStatus::infeasible) << algorithm_name(a);
    EXPECT_GT(r.violation, 0.4) << algorithm_name(a);  // x >= 1.5 and x <= 0.5: at least 0.5
  }
}

TEST(NloptSolver, EvaluationLimitIsReported) {
  const SmallProblem problem(false);
  SolverOptions o;
  o.algorithm = Algorithm::nelder_mead;
  o.max_evaluations = 5;
  const SolveResult r = solve(problem, std::vector<double>{2.5, -2.5}, o);
  EXPECT_EQ(r.nlopt_code, 5);  // NLOPT_MAXEVAL_REACHED
  EXPECT_LE(r.evaluations, 5);
  EXPECT_NE(r.status, SolveStatus::converged);
}

TEST(NloptSolver, MultiStartIsIndependentOfTheThreadCount) {
  const SmallProblem problem(false);
  std::vector<std::vector<double>> starts{{2.5, -2.5}, {-1, 2}, {0.3, 0.3}, {-2.9, 2.9}};
  SolverOptions o;
  o.algorithm = Algorithm::cobyla;
  const MultiStartResult one = solve_multistart(problem, starts, o, 1);
  const MultiStartResult two = solve_multistart(problem, starts, o, 2);
  ASSERT_EQ(one.runs.size(), two.runs.size());
  for (std::size_t i = 0; i < one.runs.size(); ++i) {
    EXPECT_EQ(one.runs[i].x, two.runs[i].x);
    EXPECT_EQ(one.runs[i].evaluations, two.runs[i].evaluations);
  }
  EXPECT_EQ(one.best_start, two.best_start);
}

TEST(NloptSolver, NamesParseAndUnknownOnesAreListed) {
  for (Algorithm a : kAll) EXPECT_EQ(parse_algorithm(algorithm_name(a)), a);
  EXPECT_EQ(test::error_of([] { parse_algorithm("bfgs"); }),
            "unknown solver 'bfgs' (choices: neldermead, sbplx, cobyla, slsqp)");
  EXPECT_THROW(parse_constraint_handling("barrier"), std::invalid_argument);
}

// Merging keeps every run in order and the best by the multi-start order:
// a feasible run beats a cheaper infeasible one.
TEST(NloptSolver, MergedRunsKeepTheBetterBest) {
  auto run = [](double cost, SolveStatus status) {
    SolveResult r;
    r.cost = cost;
    r.status = status;
    r.violation = is_feasible(status) ? 0 : 1;
    return r;
  };
  MultiStartResult search;
  search.runs = {run(5, SolveStatus::converged)};
  search.best = search.runs[0];
  MultiStartResult more;
  more.runs = {run(1, SolveStatus::infeasible), run(4, SolveStatus::evaluation_limit)};
  EXPECT_TRUE(merge_runs(search, more));
  ASSERT_EQ(search.runs.size(), 3u);
  EXPECT_EQ(search.best.cost, 4);
  EXPECT_EQ(search.best_start, 2u);
  more.runs = {run(4.5, SolveStatus::converged)};
  EXPECT_FALSE(merge_runs(search, more));
  EXPECT_EQ(search.best_start, 2u);
  EXPECT_EQ(search.runs.size(), 4u);
}

}  // namespace
}  // namespace gaitlab
