// The method check with a known answer (Nagurka & Yen 1990, after Kirk):
// the damped double integrator xdd = -xd + u on [0, 2] with x(0) = xd(0) = 0,
// x(2) = 5, xd(2) = 2, minimizing J = 1/2 int u^2 dt. Built from the same
// quintic-Fourier parameterization, quadrature and solvers as the paper's
// problem, so that reproducing J* checks all three.
#pragma once

#include "optim/coordinate_weights.hpp"
#include "optim/nlp_problem.hpp"

namespace gaitlab {

// The analytic optimum: u*(t) = 7.2918 - 1.18696 e^t, J* = 16.7507.
inline constexpr double kKirkOptimalCost = 16.7507;

class KirkProblem final : public NlpProblem {
 public:
  // K Fourier terms, N (even) Simpson intervals.
  KirkProblem(int fourier_terms, int intervals);

  std::size_t dimension() const override { return names_.size(); }
  std::size_t equality_count() const override { return 0; }
  std::size_t inequality_count() const override { return 0; }
  const std::vector<double>& lower_bounds() const override { return lower_; }
  const std::vector<double>& upper_bounds() const override { return upper_; }
  const std::vector<std::string>& variable_names() const override { return names_; }
  double constraint_tolerance() const override { return 1e-9; }
  bool has_gradients() const override { return true; }
  void evaluate(std::span<const double> x, bool gradients, NlpEvaluation& out) const override;

  // The control u(t) = xdd + xd of a solution, at time t.
  double control(std::span<const double> x, double t) const;

 private:
  static constexpr double kDuration = 2.0;
  int fourier_terms_;
  QuinticFourierBasis basis_;
  CoordinateWeights weights_;
  std::vector<std::string> names_;
  std::vector<double> lower_, upper_;
  Eigen::MatrixXd basis_d1_, basis_d2_;  // at the nodes
  Eigen::VectorXd simpson_;              // weights on [0, 2]
};

}  // namespace gaitlab
