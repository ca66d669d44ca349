// The Nelder-Mead simplex with dimension-adaptive coefficients (Gao and Han,
// "Implementing the Nelder-Mead simplex algorithm with adaptive
// parameters", Comput. Optim. Appl. 51, 2012): reflection 1, expansion
// 1 + 2/n, contraction 3/4 - 1/(2n), shrink 1 - 1/n. With the standard
// coefficients (1, 2, 1/2, 1/2) the expansion step dominates in 30+
// dimensions and the simplex flattens before it gets anywhere; the adaptive
// ones keep it moving (docs/optimizer.md, "Nelder-Mead made to work").
// NLopt's LN_NELDERMEAD has the standard coefficients fixed, hence this.
// Unconstrained: the caller folds bounds and constraints into f.
#pragma once

#include <functional>
#include <span>
#include <vector>

namespace gaitlab {

struct SimplexSettings {
  long max_evaluations = 10000;
  // Stops when every vertex lies within size_tolerance of the best in every
  // coordinate, or the vertices' values spread less than value_tolerance
  // relative to the best.
  double size_tolerance = 1e-9;
  double value_tolerance = 1e-13;
};

struct SimplexResult {
  std::vector<double> x;  // the best vertex
  double value = 0;
  long evaluations = 0;
  bool converged = false;  // a tolerance met, not the evaluation limit
};

// Minimizes f from the simplex {start, start + edge_i e_i}: edge_i is the
// first step along coordinate i (its sign chosen by the caller).
SimplexResult adaptive_nelder_mead(const std::function<double(std::span<const double>)>& f,
                                   std::span<const double> start, std::span<const double> edges,
                                   const SimplexSettings& settings);

}  // namespace gaitlab
