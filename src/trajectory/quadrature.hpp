// Composite Simpson's rule, the paper's quadrature for the performance index.
#pragma once

#include <span>
#include <vector>

namespace gaitlab {

// Weights of composite Simpson's rule on `intervals` equal intervals over a
// span of length `length`: (h/3)(1, 4, 2, 4, ..., 2, 4, 1), h = length /
// intervals. Throws std::invalid_argument unless intervals is even and >= 2.
std::vector<double> simpson_weights(int intervals, double length);

// The integral of f sampled at intervals + 1 equally spaced points.
double simpson_integral(std::span<const double> f, double length);

}  // namespace gaitlab
