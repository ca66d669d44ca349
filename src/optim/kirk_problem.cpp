#include "optim/kirk_problem.hpp"

#include "trajectory/quadrature.hpp"

namespace gaitlab {

KirkProblem::KirkProblem(int fourier_terms, int intervals)
    : fourier_terms_(fourier_terms), basis_(fourier_terms) {
  const int K = fourier_terms;
  std::vector<WeightSource> s(basis_.size());
  const auto add = [&](const std::string& name, double bound) {
    names_.push_back(name);
    lower_.push_back(-bound);
    upper_.push_back(bound);
    return static_cast<int>(names_.size()) - 1;
  };
  s[0] = {-1, 0.0, 0};  // x(0)
  s[1] = {-1, 0.0, 1};  // xd(0)
  s[2] = {add("xdd(0)", 100.0), 0, 2};
  s[3] = {-1, 5.0, 0};  // x(2)
  s[4] = {-1, 2.0, 1};  // xd(2)
  s[5] = {add("xdd(2)", 100.0), 0, 2};
  for (int k = 0; k < K; ++k) {
    s[6 + k] = {add("a" + std::to_string(k + 1), 10.0), 0, 0};
    s[6 + K + k] = {add("b" + std::to_string(k + 1), 10.0), 0, 0};
  }
  weights_ = CoordinateWeights(std::move(s));

  const int nb = basis_.size();
  basis_d1_.resize(intervals + 1, nb);
  basis_d2_.resize(intervals + 1, nb);
  Eigen::VectorXd v(nb), d1(nb), d2(nb);
  for (int i = 0; i <= intervals; ++i) {
    basis_.evaluate(static_cast<double>(i) / intervals, v, d1, d2);
    basis_d1_.row(i) = d1;
    basis_d2_.row(i) = d2;
  }
  const std::vector<double> w = simpson_weights(intervals, kDuration);
  simpson_ = Eigen::Map<const Eigen::VectorXd>(w.data(), intervals + 1);
}

void KirkProblem::evaluate(std::span<const double> x, bool gradients, NlpEvaluation& out) const {
  const double T = kDuration;
  const DurationPowers tf(T);
  const Eigen::VectorXd w = weights_.weights(x, tf);
  // u = xdd + xd at every node; both are linear in the weights.
  const Eigen::MatrixXd du_dw = basis_d2_ / (T * T) + basis_d1_ / T;
  const Eigen::VectorXd u = du_dw * w;
  out.cost = 0.5 * simpson_.dot(u.cwiseAbs2());
  out.equality.clear();
  out.inequality.clear();
  if (!gradients) return;
  out.cost_gradient.assign(dimension(), 0.0);
  const Eigen::VectorXd dJ_dw = du_dw.transpose() * simpson_.cwiseProduct(u);
  weights_.add_gradient(dJ_dw, 1.0, x, tf, /*tf_variable=*/-1, out.cost_gradient.data());
}

double KirkProblem::control(std::span<const double> x, double t) const {
  const QuinticFourier path = weights_.trajectory(x, kDuration, fourier_terms_);
  const BoundaryState s = path.at(t);
  return s.acceleration + s.rate;
}

}  // namespace gaitlab
