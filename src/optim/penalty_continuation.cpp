#include "optim/penalty_continuation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "optim/adaptive_nelder_mead.hpp"

namespace gaitlab {
namespace {

// The penalized cost on the unit box, counting problem evaluations.
class PenalizedCost {
 public:
  PenalizedCost(const NlpProblem& problem, std::span<const double> start)
      : problem_(problem), lower_(problem.lower_bounds()), upper_(problem.upper_bounds()) {
    problem_.evaluate(start, false, evaluation_);
    ++evaluations_;
    scale_ =
        std::isfinite(evaluation_.cost) && evaluation_.cost != 0 ? std::abs(evaluation_.cost) : 1.0;
  }

  std::vector<double> to_unit(std::span<const double> x) const {
    std::vector<double> y(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      y[i] = std::clamp((x[i] - lower_[i]) / (upper_[i] - lower_[i]), 0.0, 1.0);
    }
    return y;
  }
  std::vector<double> to_problem(std::span<const double> y) const {
    std::vector<double> x(y.size());
    for (std::size_t i = 0; i < y.size(); ++i) {
      x[i] = lower_[i] + std::clamp(y[i], 0.0, 1.0) * (upper_[i] - lower_[i]);
    }
    return x;
  }

  void set_weight(double w) { weight_ = w; }
  long evaluations() const { return evaluations_; }

  double operator()(std::span<const double> y) {
    ++evaluations_;
    double outside = 0;
    for (double v : y) {
      const double d = v < 0 ? -v : v > 1 ? v - 1 : 0.0;
      outside += d * d;
    }
    problem_.evaluate(to_problem(y), false, evaluation_);
    if (!std::isfinite(evaluation_.cost)) return HUGE_VAL;
    double violation = outside;
    for (double h : evaluation_.equality) violation += h * h;
    // Only the violated rows: adding the others' 0 changes no bit of the sum
    // (it is never -0), and most rows hold, so the running sum's chain of
    // dependent additions is the violated rows alone.
    for (double g : evaluation_.inequality) {
      if (g > 0) violation += g * g;
    }
    return evaluation_.cost / scale_ + weight_ * violation;
  }

 private:
  const NlpProblem& problem_;
  const std::vector<double>& lower_;
  const std::vector<double>& upper_;
  NlpEvaluation evaluation_;
  double scale_ = 1;
  double weight_ = 1;
  long evaluations_ = 0;
};

// Edges with an equal second-order rise of F along each: F''_i e_i^2 / 2 =
// |F(y)|, at most `longest`, and pointing into the box.
std::vector<double> shaped_edges(PenalizedCost& f, const std::vector<double>& y, double longest) {
  constexpr double h = 1e-3;  // of the unit range: well above the cost's rounding
  const double at = f(y);
  std::vector<double> edges(y.size()), probe = y;
  for (std::size_t i = 0; i < y.size(); ++i) {
    probe[i] = y[i] + h;
    const double up = f(probe);
    probe[i] = y[i] - h;
    const double down = f(probe);
    probe[i] = y[i];
    const double curvature = (up - 2 * at + down) / (h * h);
    double e = curvature > 0 ? std::sqrt(2 * std::abs(at) / curvature) : longest;
    e = std::clamp(e, 1e-4, longest);
    edges[i] = y[i] + e <= 1 ? e : -e;
  }
  return edges;
}

}  // namespace

SolveResult solve_by_penalty_continuation(const NlpProblem& problem, std::span<const double> start,
                                          const SolverOptions& options) {
  const auto began = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  };
  PenalizedCost f(problem, start);
  std::vector<double> y = f.to_unit(start);
  bool out_of_time = false;
  for (int k = 0; k < kContinuationStages && !out_of_time; ++k) {
    f.set_weight(std::pow(kContinuationRatio, k));
    const long stage_end =
        static_cast<long>(options.max_evaluations) * (k + 1) / kContinuationStages;
    const std::vector<double> edges = shaped_edges(f, y, kContinuationFirstEdge / (1 + k));
    double value = f(y);
    while (f.evaluations() < stage_end) {
      SimplexSettings s;
      s.max_evaluations = stage_end - f.evaluations();
      // By reference: a std::function would copy f and its evaluation count.
      const SimplexResult run = adaptive_nelder_mead(std::ref(f), y, edges, s);
      const bool improved = run.value < value - 1e-12 * std::abs(value);
      if (run.value < value) {
        y = run.x;
        value = run.value;
      }
      if (options.max_seconds > 0 && elapsed() >= options.max_seconds) out_of_time = true;
      if (!improved || out_of_time) break;  // a fresh simplex found nothing better
    }
  }

  SolveResult r;
  r.x = f.to_problem(y);
  NlpEvaluation final_point;
  problem.evaluate(r.x, false, final_point);
  r.cost = final_point.cost;
  r.violation = max_violation(final_point);
  r.evaluations = f.evaluations() + 1;
  const bool feasible = std::isfinite(r.cost) && r.violation <= problem.constraint_tolerance();
  r.status = !feasible                                  ? SolveStatus::infeasible
             : out_of_time                              ? SolveStatus::time_limit
             : r.evaluations >= options.max_evaluations ? SolveStatus::evaluation_limit
                                                        : SolveStatus::converged;
  r.message =
      "penalty continuation, " + std::to_string(kContinuationStages) + " stages, weights 1 to " +
      std::to_string(static_cast<long long>(std::pow(kContinuationRatio, kContinuationStages - 1)));
  r.seconds = elapsed();
  return r;
}

}  // namespace gaitlab
