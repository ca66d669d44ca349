// A nonlinear program as the solvers see it: minimize cost(x) subject to
// equality(x) = 0, inequality(x) <= 0 and lower <= x <= upper. Problems
// (the paper's first step, the Kirk check) implement it; solvers know
// nothing else about them.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace gaitlab {

// One evaluation at x. Jacobians are row-major: entry (i, j) at
// [i * dimension + j] is d(constraint i)/d(x_j).
struct NlpEvaluation {
  double cost = 0;
  std::vector<double> equality;
  std::vector<double> inequality;
  std::vector<double> cost_gradient;        // filled only when gradients are requested
  std::vector<double> equality_jacobian;    // "
  std::vector<double> inequality_jacobian;  // "
};

class NlpProblem {
 public:
  virtual ~NlpProblem() = default;

  virtual std::size_t dimension() const = 0;
  virtual std::size_t equality_count() const = 0;
  virtual std::size_t inequality_count() const = 0;

  // Box bounds, one entry per variable; the solvers search inside them.
  virtual const std::vector<double>& lower_bounds() const = 0;
  virtual const std::vector<double>& upper_bounds() const = 0;
  // A name per variable ("tf", "th1(tf)", "a2,1", ...), for reports.
  virtual const std::vector<std::string>& variable_names() const = 0;

  // Each constraint holds when |h| <= tolerance or g <= tolerance, in the
  // constraint's own units.
  virtual double constraint_tolerance() const = 0;

  // Fills out (resizing its vectors) at x; the Jacobians and the cost
  // gradient only when `gradients`. Problems without analytic gradients
  // throw std::logic_error when asked for them.
  virtual void evaluate(std::span<const double> x, bool gradients, NlpEvaluation& out) const = 0;
  virtual bool has_gradients() const = 0;
};

// The largest violation at an evaluation: max(|h_i|, g_j, 0).
double max_violation(const NlpEvaluation& e);

}  // namespace gaitlab
