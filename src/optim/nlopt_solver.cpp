#include "optim/nlopt_solver.hpp"

#include "optim/penalty_continuation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <nlopt.hpp>
#include <stdexcept>

#include "parallel/parallel_for.hpp"
#include "util/named_values.hpp"

namespace gaitlab {

namespace {

constexpr Named<Algorithm> kAlgorithms[] = {{Algorithm::nelder_mead, "neldermead"},
                                            {Algorithm::sbplx, "sbplx"},
                                            {Algorithm::cobyla, "cobyla"},
                                            {Algorithm::slsqp, "slsqp"}};
constexpr Named<ConstraintHandling> kConstraintHandlings[] = {
    {ConstraintHandling::penalty, "penalty"},
    {ConstraintHandling::auglag, "auglag"},
    {ConstraintHandling::continuation, "continuation"}};
constexpr Named<SolveStatus> kStatuses[] = {
    {SolveStatus::converged, "converged"},   {SolveStatus::evaluation_limit, "evaluation_limit"},
    {SolveStatus::time_limit, "time_limit"}, {SolveStatus::roundoff_limited, "roundoff_limited"},
    {SolveStatus::infeasible, "infeasible"}, {SolveStatus::failed, "failed"}};

// The solver's view of a problem: variables scaled to [0, 1] by their bounds
// (so one simplex size and one tolerance fit angles, rates and times alike),
// and a cache, because NLopt asks for the cost and the constraints at the
// same point in separate calls.
class ScaledProblem {
 public:
  ScaledProblem(const NlpProblem& problem, const SolverOptions& options)
      : problem_(problem),
        options_(options),
        lower_(problem.lower_bounds()),
        width_(problem.dimension()),
        x_(problem.dimension()) {
    for (std::size_t i = 0; i < width_.size(); ++i) {
      width_[i] = problem.upper_bounds()[i] - lower_[i];
    }
  }

  std::size_t n() const { return width_.size(); }

  // The cost as the solver sees it is divided by |cost(start)|, so that it is
  // of order one like the constraints; SLSQP's line search and the
  // tolerances are poorly served by a cost of 1e6 beside constraints of 1e-6.
  void set_cost_scale_at(const double* y) {
    const double c = std::abs(at(y, false).cost);
    cost_scale_ = std::isfinite(c) && c > 0 ? c : 1.0;
  }
  const NlpProblem& problem() const { return problem_; }
  long evaluations() const { return evaluations_; }

  std::vector<double> to_unit(std::span<const double> x) const {
    std::vector<double> y(n());
    for (std::size_t i = 0; i < n(); ++i) {
      y[i] = width_[i] > 0 ? std::clamp((x[i] - lower_[i]) / width_[i], 0.0, 1.0) : 0.0;
    }
    return y;
  }
  // y outside [0, 1] (the penalty mode's unbounded simplex) maps to the
  // nearest point of the box.
  std::vector<double> to_problem(const double* y) const {
    std::vector<double> x(n());
    for (std::size_t i = 0; i < n(); ++i) x[i] = lower_[i] + width_[i] * std::clamp(y[i], 0.0, 1.0);
    return x;
  }

  const NlpEvaluation& at(const double* y, bool gradients) {
    const bool same = have_ && std::memcmp(y, y_.data(), n() * sizeof(double)) == 0;
    if (!same || (gradients && !have_gradients_)) {
      y_.assign(y, y + n());
      x_ = to_problem(y);
      problem_.evaluate(x_, gradients, evaluation_);
      have_ = true;
      have_gradients_ = gradients;
      if (!same) ++evaluations_;
    }
    return evaluation_;
  }

  // Chain rule for the scaling: d/dy_j = width_j d/dx_j.
  void scale_gradient(const std::vector<double>& dx, double* dy, std::size_t rows) const {
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t j = 0; j < n(); ++j) dy[r * n() + j] = dx[r * n() + j] * width_[j];
    }
  }

  static double cost(unsigned, const double* y, double* grad, void* data) {
    auto& self = *static_cast<ScaledProblem*>(data);
    const NlpEvaluation& e = self.at(y, grad != nullptr);
    if (grad) {
      self.scale_gradient(e.cost_gradient, grad, 1);
      for (std::size_t j = 0; j < self.n(); ++j) grad[j] /= self.cost_scale_;
    }
    return std::isfinite(e.cost) ? e.cost / self.cost_scale_ : std::numeric_limits<double>::max();
  }

  // Exact L1 penalty, with the box as one more constraint: the simplex runs
  // unbounded and a point outside the box is evaluated at its projection plus
  // the distance. NLopt's own bound handling projects the simplex's vertices
  // onto the box, which flattens the simplex against a bound for good.
  static double penalized_cost(unsigned, const double* y, double*, void* data) {
    auto& self = *static_cast<ScaledProblem*>(data);
    std::vector<double>& inside = self.projected_;
    inside.assign(y, y + self.n());
    double violation = 0;
    for (double& v : inside) {
      const double clipped = std::clamp(v, 0.0, 1.0);
      violation += std::abs(v - clipped);
      v = clipped;
    }
    const NlpEvaluation& e = self.at(inside.data(), false);
    for (double h : e.equality) violation += std::abs(h);
    for (double g : e.inequality) violation += std::max(g, 0.0);
    const double p = e.cost / self.cost_scale_ + self.options_.penalty_weight * violation;
    return std::isfinite(p) ? p : std::numeric_limits<double>::max();
  }

  static void equality(unsigned m, double* out, unsigned, const double* y, double* grad,
                       void* data) {
    auto& self = *static_cast<ScaledProblem*>(data);
    const NlpEvaluation& e = self.at(y, grad != nullptr);
    std::copy_n(e.equality.begin(), m, out);
    if (grad) self.scale_gradient(e.equality_jacobian, grad, m);
  }

  static void inequality(unsigned m, double* out, unsigned, const double* y, double* grad,
                         void* data) {
    auto& self = *static_cast<ScaledProblem*>(data);
    const NlpEvaluation& e = self.at(y, grad != nullptr);
    std::copy_n(e.inequality.begin(), m, out);
    if (grad) self.scale_gradient(e.inequality_jacobian, grad, m);
  }

 private:
  const NlpProblem& problem_;
  const SolverOptions& options_;
  std::vector<double> lower_;
  std::vector<double> width_;
  std::vector<double> y_;
  std::vector<double> x_;
  std::vector<double> projected_;
  NlpEvaluation evaluation_;
  bool have_ = false;
  bool have_gradients_ = false;
  long evaluations_ = 0;
  double cost_scale_ = 1.0;
};

nlopt::algorithm nlopt_algorithm(Algorithm a) {
  switch (a) {
    case Algorithm::nelder_mead:
      return nlopt::LN_NELDERMEAD;
    case Algorithm::sbplx:
      return nlopt::LN_SBPLX;
    case Algorithm::cobyla:
      return nlopt::LN_COBYLA;
    case Algorithm::slsqp:
      return nlopt::LD_SLSQP;
  }
  throw std::logic_error("unknown algorithm");
}

void set_stopping(nlopt::opt& o, const SolverOptions& options, std::size_t n) {
  o.set_xtol_abs(std::vector<double>(n, options.xtol));
  o.set_ftol_rel(options.ftol_rel);
  o.set_maxeval(options.max_evaluations);
  if (options.max_seconds > 0) o.set_maxtime(options.max_seconds);
}

std::string nlopt_reason(int code) {
  switch (code) {
    case NLOPT_SUCCESS:
      return "success";
    case NLOPT_STOPVAL_REACHED:
      return "stopval reached";
    case NLOPT_FTOL_REACHED:
      return "ftol reached";
    case NLOPT_XTOL_REACHED:
      return "xtol reached";
    case NLOPT_MAXEVAL_REACHED:
      return "evaluation limit reached";
    case NLOPT_MAXTIME_REACHED:
      return "time limit reached";
    case NLOPT_ROUNDOFF_LIMITED:
      return "roundoff-limited";
    case NLOPT_FORCED_STOP:
      return "forced stop";
    case NLOPT_OUT_OF_MEMORY:
      return "out of memory";
    case NLOPT_INVALID_ARGS:
      return "invalid arguments";
    default:
      return "failure";
  }
}

}  // namespace

Algorithm parse_algorithm(const std::string& name) {
  return parse_named(kAlgorithms, name, "solver");
}
std::string algorithm_name(Algorithm a) { return name_of(kAlgorithms, a); }
ConstraintHandling parse_constraint_handling(const std::string& name) {
  return parse_named(kConstraintHandlings, name, "constraint handling");
}
std::string constraint_handling_name(ConstraintHandling c) {
  return name_of(kConstraintHandlings, c);
}
std::string status_name(SolveStatus s) { return name_of(kStatuses, s); }

bool is_feasible(SolveStatus s) { return s != SolveStatus::infeasible && s != SolveStatus::failed; }

namespace {

SolveResult solve_once(const NlpProblem& problem, std::span<const double> start,
                       const SolverOptions& options) {
  const auto began = std::chrono::steady_clock::now();
  ScaledProblem scaled(problem, options);
  const std::size_t n = scaled.n();
  const bool simplex =
      options.algorithm == Algorithm::nelder_mead || options.algorithm == Algorithm::sbplx;
  const bool penalty = simplex && options.constraints == ConstraintHandling::penalty;
  const bool auglag = simplex && options.constraints == ConstraintHandling::auglag;

  nlopt::opt o(auglag ? nlopt::AUGLAG : nlopt_algorithm(options.algorithm),
               static_cast<unsigned>(n));
  if (!penalty) {  // the penalty carries the box itself (penalized_cost)
    o.set_lower_bounds(std::vector<double>(n, 0.0));
    o.set_upper_bounds(std::vector<double>(n, 1.0));
  }
  set_stopping(o, options, n);
  if (penalty) {
    o.set_min_objective(&ScaledProblem::penalized_cost, &scaled);
  } else {
    o.set_min_objective(&ScaledProblem::cost, &scaled);
    // NLopt's feasibility tolerance, half the problem's so that what NLopt
    // accepts the problem also accepts.
    const double tol = 0.5 * problem.constraint_tolerance();
    if (problem.equality_count() > 0) {
      o.add_equality_mconstraint(&ScaledProblem::equality, &scaled,
                                 std::vector<double>(problem.equality_count(), tol));
    }
    if (problem.inequality_count() > 0) {
      o.add_inequality_mconstraint(&ScaledProblem::inequality, &scaled,
                                   std::vector<double>(problem.inequality_count(), tol));
    }
  }
  if (auglag) {
    nlopt::opt local(nlopt_algorithm(options.algorithm), static_cast<unsigned>(n));
    set_stopping(local, options, n);
    local.set_initial_step(options.initial_step);
    o.set_local_optimizer(local);
  }
  if (simplex || options.algorithm == Algorithm::cobyla) o.set_initial_step(options.initial_step);

  std::vector<double> y = scaled.to_unit(start);
  scaled.set_cost_scale_at(y.data());
  double f = 0;
  SolveResult r;
  try {
    r.nlopt_code = o.optimize(y, f);
  } catch (const nlopt::roundoff_limited&) {
    r.nlopt_code = NLOPT_ROUNDOFF_LIMITED;
  } catch (const nlopt::forced_stop&) {
    r.nlopt_code = NLOPT_FORCED_STOP;
  } catch (const std::bad_alloc&) {
    r.nlopt_code = NLOPT_OUT_OF_MEMORY;
  } catch (const std::invalid_argument&) {
    r.nlopt_code = NLOPT_INVALID_ARGS;
  } catch (const std::runtime_error&) {
    r.nlopt_code = NLOPT_FAILURE;
  }
  // After a throw y still holds NLopt's last point; re-evaluate it rather
  // than trust the solver's word (toolchain notes: a -4 can be infeasible).
  // A penalty-mode point outside the box is taken at its projection.
  r.x = scaled.to_problem(y.data());
  NlpEvaluation final_point;
  problem.evaluate(r.x, false, final_point);
  r.cost = final_point.cost;
  r.violation = max_violation(final_point);
  r.evaluations = scaled.evaluations();
  r.message = nlopt_reason(r.nlopt_code);

  const bool feasible = std::isfinite(r.cost) && r.violation <= problem.constraint_tolerance();
  if (r.nlopt_code < 0 && r.nlopt_code != NLOPT_ROUNDOFF_LIMITED) {
    r.status = SolveStatus::failed;
  } else if (!feasible) {
    r.status = SolveStatus::infeasible;
  } else if (r.nlopt_code == NLOPT_MAXEVAL_REACHED) {
    r.status = SolveStatus::evaluation_limit;
  } else if (r.nlopt_code == NLOPT_MAXTIME_REACHED) {
    r.status = SolveStatus::time_limit;
  } else if (r.nlopt_code == NLOPT_ROUNDOFF_LIMITED) {
    r.status = SolveStatus::roundoff_limited;
  } else {
    r.status = SolveStatus::converged;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return r;
}

}  // namespace

// The order in which results are preferred: feasible first, then by cost, an
// infeasible one by its violation.
bool better(const SolveResult& a, const SolveResult& b) {
  const bool fa = is_feasible(a.status), fb = is_feasible(b.status);
  if (fa != fb) return fa;
  return fa ? a.cost < b.cost : a.violation < b.violation;
}

bool merge_runs(MultiStartResult& search, const MultiStartResult& more) {
  bool improved = false;
  for (const SolveResult& run : more.runs) {
    search.runs.push_back(run);
    if (better(run, search.best)) {
      search.best = run;
      search.best_start = search.runs.size() - 1;
      improved = true;
    }
  }
  return improved;
}

SolveResult solve(const NlpProblem& problem, std::span<const double> start,
                  const SolverOptions& options) {
  if (start.size() != problem.dimension()) {
    throw std::invalid_argument("start has " + std::to_string(start.size()) +
                                " entries, the problem " + std::to_string(problem.dimension()));
  }
  if (options.algorithm == Algorithm::slsqp && !problem.has_gradients()) {
    throw std::invalid_argument("slsqp needs gradients, which this problem does not provide");
  }
  if (options.constraints == ConstraintHandling::continuation) {
    if (options.algorithm == Algorithm::nelder_mead) {
      return solve_by_penalty_continuation(problem, start, options);
    }
    if (options.algorithm == Algorithm::sbplx) {
      throw std::invalid_argument(
          "constraints continuation is Nelder-Mead's (--solver neldermead); sbplx takes penalty "
          "or auglag");
    }
  }
  SolveResult best = solve_once(problem, start, options);
  const bool simplex =
      options.algorithm == Algorithm::nelder_mead || options.algorithm == Algorithm::sbplx;
  if (!simplex) return best;
  long evaluations = best.evaluations;
  double seconds = best.seconds;
  for (int k = 1; k <= options.restarts; ++k) {
    const bool out_of_budget = best.nlopt_code == NLOPT_MAXEVAL_REACHED ||
                               best.nlopt_code == NLOPT_MAXTIME_REACHED ||
                               evaluations >= options.max_evaluations ||
                               (options.max_seconds > 0 && seconds >= options.max_seconds);
    if (out_of_budget) break;
    SolverOptions remaining = options;
    remaining.max_evaluations = static_cast<int>(options.max_evaluations - evaluations);
    if (options.max_seconds > 0) remaining.max_seconds = options.max_seconds - seconds;
    SolveResult next = solve_once(problem, best.x, remaining);
    evaluations += next.evaluations;
    seconds += next.seconds;
    // Improved: now feasible, or a cost change beyond ftol_rel, or half the violation.
    const bool improved =
        better(next, best) &&
        (is_feasible(next.status) != is_feasible(best.status) ||
         std::abs(next.cost - best.cost) > options.ftol_rel * std::abs(best.cost) ||
         next.violation < 0.5 * best.violation);
    if (better(next, best)) best = std::move(next);
    best.restarts = k;
    if (!improved) break;
  }
  best.evaluations = evaluations;
  best.seconds = seconds;
  // Restarts that used up the budget leave the search unfinished.
  if (is_feasible(best.status) && evaluations >= options.max_evaluations) {
    best.status = SolveStatus::evaluation_limit;
  }
  return best;
}

MultiStartResult solve_multistart(const NlpProblem& problem,
                                  const std::vector<std::vector<double>>& starts,
                                  const SolverOptions& options, unsigned threads) {
  if (starts.empty()) throw std::invalid_argument("multi-start needs at least one start");
  MultiStartResult out;
  out.runs.resize(starts.size());
  parallel_for(starts.size(), threads,
               [&](std::size_t i) { out.runs[i] = solve(problem, starts[i], options); });

  for (std::size_t i = 1; i < out.runs.size(); ++i) {
    if (better(out.runs[i], out.runs[out.best_start])) out.best_start = i;
  }
  out.best = out.runs[out.best_start];
  return out;
}

}  // namespace gaitlab
