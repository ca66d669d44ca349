#include "trajectory/quadrature.hpp"

#include <stdexcept>
#include <string>

namespace gaitlab {

std::vector<double> simpson_weights(int intervals, double length) {
  if (intervals < 2 || intervals % 2 != 0) {
    throw std::invalid_argument("Simpson's rule needs an even number of intervals >= 2, got " +
                                std::to_string(intervals));
  }
  const double third = length / intervals / 3.0;
  std::vector<double> w(intervals + 1);
  for (int i = 0; i <= intervals; ++i) {
    w[i] = third * (i == 0 || i == intervals ? 1.0 : (i % 2 ? 4.0 : 2.0));
  }
  return w;
}

double simpson_integral(std::span<const double> f, double length) {
  const std::vector<double> w = simpson_weights(static_cast<int>(f.size()) - 1, length);
  double sum = 0;
  for (std::size_t i = 0; i < f.size(); ++i) sum += w[i] * f[i];
  return sum;
}

}  // namespace gaitlab
