#include "optim/coordinate_weights.hpp"

namespace gaitlab {

Eigen::VectorXd CoordinateWeights::weights(std::span<const double> x,
                                           const DurationPowers& tf) const {
  Eigen::VectorXd w(sources_.size());
  for (std::size_t m = 0; m < sources_.size(); ++m) {
    w(m) = value(m, x) * tf.power[sources_[m].tf_power];
  }
  return w;
}

QuinticFourier CoordinateWeights::trajectory(std::span<const double> x, double tf,
                                             int fourier_terms) const {
  const BoundaryState start{value(0, x), value(1, x), value(2, x)};
  const BoundaryState end{value(3, x), value(4, x), value(5, x)};
  std::vector<double> cosine, sine;
  for (int k = 0; k < fourier_terms; ++k) {
    cosine.push_back(value(6 + k, x));
    sine.push_back(value(6 + fourier_terms + k, x));
  }
  return QuinticFourier(start, end, std::move(cosine), std::move(sine), tf);
}

}  // namespace gaitlab
