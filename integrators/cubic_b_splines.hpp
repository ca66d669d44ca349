// Five cardinal cubic B-splines on one uniform grid: the cubic interpolation
// of a sampled torque table (integrators/torque_input.hpp). Each channel is
// Boost's cardinal_cubic_b_spline (end derivatives estimated from the data),
// computed with Boost 1.74's own arithmetic so that every value has its bits;
// what differs is that the five channels share the grid, so the argument's
// place on it and the B3 basis weights there are computed once per time,
// not once per joint: the right-hand side of a sampled-input trial asks for
// all five torques at every stage (docs/performance.md, "Measured reasons
// behind the integrators' and model's design").
#pragma once

#include <vector>

#include "model/types.hpp"

namespace gaitlab {

class CubicBSplines {
 public:
  // Channel j interpolates samples[i](j) at a + i h. Throws
  // std::invalid_argument for fewer than 5 samples (the end-derivative
  // estimates need 5), a non-finite or NaN sample, or h <= 0.
  CubicBSplines(const std::vector<Vector5>& samples, double a, double h);

  // The five splines at x, each equal bit for bit to
  // boost::math::interpolators::cardinal_cubic_b_spline<double> built from
  // the same channel (tests/integrators/cubic_b_splines_test.cpp).
  Vector5 operator()(double x) const;

 private:
  // The B-spline coefficients of every channel, interleaved: beta_[5 k + j]
  // is channel j's coefficient k (n + 2 of them), so one grid point's five
  // coefficients are adjacent.
  std::vector<double> beta_;
  Vector5 average_;  // each channel's mean, subtracted before the fit
  double a_ = 0, h_inv_ = 0;
};

}  // namespace gaitlab
