// The paper's simplex made to work on the constrained first step
// (docs/optimizer.md, "Nelder-Mead made to work"): a quadratic penalty
// whose weight rises stage by stage, 1, 1e2, ..., 1e8 against the cost
// scaled to 1 at the start, each stage an adaptive Nelder-Mead
// (optim/adaptive_nelder_mead.hpp) restarted at the best point so far
// with a fresh simplex shaped by the penalized cost's curvature along each
// variable (the variables scaled to [0, 1] by their bounds).
//   F_k(y) = J(x(y)) / J(x0) + w_k (sum h^2 + sum max(g, 0)^2 + |y - clip(y)|^2)
// A low first weight lets the simplex cross infeasible ground to a good
// basin; the last leaves a violation of order 1 / w.
#pragma once

#include <span>

#include "optim/nlopt_solver.hpp"

namespace gaitlab {

// Stages of the continuation and their weights: w_k = ratio^k, k < stages.
inline constexpr int kContinuationStages = 5;
inline constexpr double kContinuationRatio = 100;
// The first simplex's edges, at most this fraction of each range (stage k:
// divided by 1 + k), shorter where the penalized cost curves strongly.
inline constexpr double kContinuationFirstEdge = 0.25;

// One continuation run from `start` within options.max_evaluations (split
// evenly over the stages) and options.max_seconds; options.restarts and
// options.initial_step do not apply.
SolveResult solve_by_penalty_continuation(const NlpProblem& problem, std::span<const double> start,
                                          const SolverOptions& options);

}  // namespace gaitlab
