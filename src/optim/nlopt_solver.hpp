// Solving an NlpProblem with NLopt: the paper's Nelder-Mead simplex and
// better algorithms beside it, chosen by name, from one or many starts.
// Outcomes are values (a status the caller reports); only invalid options
// throw.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "optim/nlp_problem.hpp"

namespace gaitlab {

enum class Algorithm {
  nelder_mead,  // the paper's simplex (NLopt LN_NELDERMEAD), derivative-free
  sbplx,        // Rowan's subplex (LN_SBPLX), Nelder-Mead on subspaces
  cobyla,       // linear approximations with native constraints (LN_COBYLA)
  slsqp,        // sequential quadratic programming with gradients (LD_SLSQP)
};

// How the unconstrained simplex methods (Nelder-Mead, Sbplx) see the
// constraints; COBYLA and SLSQP always take them natively.
enum class ConstraintHandling {
  penalty,  // exact L1 penalty: cost + weight * (sum |h| + sum max(g, 0))
  auglag,   // NLopt's augmented Lagrangian (AUGLAG) around the simplex method
  // Nelder-Mead only: a quadratic penalty whose weight rises 1 to 1e8 over
  // five stages, each an adaptive Nelder-Mead restarted at the best point
  // (optim/penalty_continuation.hpp); penalty_weight, restarts and
  // initial_step do not apply.
  continuation,
};

Algorithm parse_algorithm(const std::string& name);  // throws std::invalid_argument
std::string algorithm_name(Algorithm a);             // "neldermead", "sbplx", ...
ConstraintHandling parse_constraint_handling(const std::string& name);
std::string constraint_handling_name(ConstraintHandling c);

struct SolverOptions {
  Algorithm algorithm = Algorithm::slsqp;
  ConstraintHandling constraints = ConstraintHandling::penalty;
  // Per unit of violation (m, rad, m/s) against the cost scaled to 1 at the
  // start (penalty only).
  double penalty_weight = 100.0;
  // Stopping: NLopt's relative tolerances on the variables scaled to [0, 1]
  // by their bounds and on the cost, and hard limits.
  double xtol = 1e-10;
  double ftol_rel = 1e-12;
  int max_evaluations = 20000;
  double max_seconds = 0;      // 0: no time limit
  double initial_step = 0.05;  // simplex size as a fraction of each variable's range
  // Nelder-Mead and Sbplx only: restart from the point reached with a fresh
  // simplex, up to this many times, while the result still improves. A
  // collapsed simplex in 30+ dimensions otherwise ends the search early.
  // max_evaluations and max_seconds bound all restarts together.
  int restarts = 0;
};

enum class SolveStatus {
  converged,         // NLopt met a tolerance and the constraints hold
  evaluation_limit,  // max_evaluations reached; constraints hold
  time_limit,        // max_seconds reached; constraints hold
  roundoff_limited,  // NLopt stopped on roundoff; constraints hold
  infeasible,        // the best point found violates a constraint
  failed,            // NLopt failed (invalid problem, out of memory, ...)
};
std::string status_name(SolveStatus s);
bool is_feasible(SolveStatus s);  // one of the first four

struct SolveResult {
  std::vector<double> x;
  double cost = 0;       // the problem's cost (never the penalty)
  double violation = 0;  // max_violation at x
  SolveStatus status = SolveStatus::failed;
  int nlopt_code = 0;    // nlopt_result
  std::string message;   // NLopt's reason, for reports
  long evaluations = 0;  // problem evaluations (cost and constraints at one x count once)
  int restarts = 0;      // simplex restarts used
  double seconds = 0;    // wall time
};

// One local solve from `start` (clipped to the bounds).
SolveResult solve(const NlpProblem& problem, std::span<const double> start,
                  const SolverOptions& options);

// The multi-start order: a feasible result beats an infeasible one; then
// the lower cost, or among infeasible ones the lower violation.
bool better(const SolveResult& a, const SolveResult& b);

struct MultiStartResult {
  SolveResult best;  // lowest cost among feasible results, else lowest violation
  std::size_t best_start = 0;
  std::vector<SolveResult> runs;  // one per start, in start order
};

// Solves from every start on up to `threads` threads (0: all cores). The
// result does not depend on the thread count: each start is independent and
// the best is chosen by (feasible, cost, start index).
MultiStartResult solve_multistart(const NlpProblem& problem,
                                  const std::vector<std::vector<double>>& starts,
                                  const SolverOptions& options, unsigned threads = 0);

// Appends `more`'s runs to `search` (after its own) and takes the better
// best of the two; true when the best is now one of `more`'s runs.
bool merge_runs(MultiStartResult& search, const MultiStartResult& more);

}  // namespace gaitlab
