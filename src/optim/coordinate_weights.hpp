// How one coordinate's quintic-Fourier basis weights are drawn from an NLP's
// decision vector: each weight is a decision variable or a fixed value,
// times tf^p (boundary rates carry tf, accelerations tf^2; see
// QuinticFourierBasis). Shared by every problem built on the paper's
// parameterization, with the chain rule for their gradients.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "trajectory/quintic_fourier.hpp"

namespace gaitlab {

// tf^p and d(tf^p)/dtf for p = 0, 1, 2: computed once per evaluation, not
// per gradient entry.
struct DurationPowers {
  explicit DurationPowers(double tf) : power{1.0, tf, tf * tf}, derivative{0.0, 1.0, 2.0 * tf} {}
  double power[3];
  double derivative[3];
};

struct WeightSource {
  int variable = -1;   // index in the decision vector, or -1 for a fixed value
  double fixed = 0.0;  // the value when variable < 0
  int tf_power = 0;    // weight = value * tf^tf_power, tf_power in 0..2
};

class CoordinateWeights {
 public:
  CoordinateWeights() = default;
  explicit CoordinateWeights(std::vector<WeightSource> sources) : sources_(std::move(sources)) {}

  // Weights for the boundary states (a free entry names its variable) and K
  // Fourier pairs, in QuinticFourierBasis order.
  const std::vector<WeightSource>& sources() const { return sources_; }

  double value(std::size_t m, std::span<const double> x) const {
    const WeightSource& s = sources_[m];
    return s.variable >= 0 ? x[s.variable] : s.fixed;
  }

  Eigen::VectorXd weights(std::span<const double> x, const DurationPowers& tf) const;

  // Adds factor * dF/dx to gradient, given dF/dw (the derivative with respect
  // to this coordinate's weights, tf held fixed). The weights' own dependence
  // on tf goes to gradient[tf_variable] when tf_variable >= 0; no source may
  // be tf itself (the caller checks). That entry is summed in a register, in
  // the same order as through memory: there each += waited on the one
  // before, a third of a constraint Jacobian's time.
  template <typename Derived>
  void add_gradient(const Eigen::MatrixBase<Derived>& d_weights, double factor,
                    std::span<const double> x, const DurationPowers& tf, int tf_variable,
                    double* gradient) const {
    double d_tf = tf_variable >= 0 ? gradient[tf_variable] : 0.0;
    for (std::size_t m = 0; m < sources_.size(); ++m) {
      const WeightSource& s = sources_[m];
      const double dw = factor * d_weights(static_cast<Eigen::Index>(m));
      if (s.variable >= 0) gradient[s.variable] += dw * tf.power[s.tf_power];
      if (tf_variable >= 0 && s.tf_power > 0) d_tf += dw * value(m, x) * tf.derivative[s.tf_power];
    }
    if (tf_variable >= 0) gradient[tf_variable] = d_tf;
  }

  // Whether some weight is variable `variable` itself.
  bool uses_variable(int variable) const {
    for (const WeightSource& s : sources_) {
      if (s.variable == variable) return true;
    }
    return false;
  }

  // The same coordinate's motion as a QuinticFourier (boundary states in time
  // units), for the optimizer's output.
  QuinticFourier trajectory(std::span<const double> x, double tf, int fourier_terms) const;

 private:
  std::vector<WeightSource> sources_;
};

}  // namespace gaitlab
