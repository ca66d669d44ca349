#include "integrators/cubic_b_splines.hpp"

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <boost/math/special_functions/trunc.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

// The fit and the evaluation follow Boost 1.74's
// boost/math/interpolators/detail/cardinal_cubic_b_spline_detail.hpp
// (Nick Thompson; Boost Software License 1.0) expression for expression:
// the same end-derivative estimates, running mean, row reduction and
// summation order, so the values are Boost's to the bit. The test compares
// them with Boost's spline itself.

namespace gaitlab {
namespace {

// Boost's b3_spline: the centred cubic B-spline B3.
double b3_spline(double x) {
  const double absx = std::abs(x);
  if (absx < 1) {
    const double y = 2 - absx;
    const double z = 1 - absx;
    return boost::math::constants::sixth<double>() * (y * y * y - 4 * z * z * z);
  }
  if (absx < 2) {
    const double y = 2 - absx;
    return boost::math::constants::sixth<double>() * y * y * y;
  }
  return 0.0;
}

// One channel's coefficients (Boost's constructor, with both end
// derivatives NaN: estimated to O(h^4) from the first and last five samples).
void fit_channel(const std::vector<double>& f, double step_size, double h_inv, double& avg,
                 std::vector<double>& beta) {
  using boost::math::constants::third;
  const std::size_t length = f.size();
  double a1;
  {
    const double t0 = 4 * (f[1] + third<double>() * f[3]);
    const double t1 = -(25 * third<double>() * f[0] + f[4]) / 4 - 3 * f[2];
    a1 = h_inv * (t0 + t1);
  }
  double b1;
  {
    const std::size_t n = length - 1;
    const double t0 = 4 * (f[n - 3] + third<double>() * f[n - 1]);
    const double t1 = -(25 * third<double>() * f[n - 4] + f[n]) / 4 - 3 * f[n - 2];
    b1 = h_inv * (t0 + t1);
  }
  beta.assign(length + 2, std::numeric_limits<double>::quiet_NaN());
  avg = 0;
  double t = 1;
  for (std::size_t i = 0; i < length; ++i) {
    avg += (f[i] - avg) / t;
    t += 1;
  }
  std::vector<double> rhs(length + 2), super_diagonal(length + 2);
  rhs[0] = -2 * step_size * a1;
  rhs[rhs.size() - 1] = -2 * step_size * b1;
  super_diagonal[0] = 0;
  for (std::size_t i = 1; i < rhs.size() - 1; ++i) {
    rhs[i] = 6 * (f[i - 1] - avg);
    super_diagonal[i] = 1;
  }
  super_diagonal[1] = 0.5;
  rhs[1] = (rhs[1] - rhs[0]) / 4;
  for (std::size_t i = 2; i < rhs.size() - 1; ++i) {
    const double diagonal = 4 - super_diagonal[i - 1];
    rhs[i] = (rhs[i] - rhs[i - 1]) / diagonal;
    super_diagonal[i] /= diagonal;
  }
  const double final_subdiag = -super_diagonal[rhs.size() - 3];
  rhs[rhs.size() - 1] = (rhs[rhs.size() - 1] - rhs[rhs.size() - 3]) / final_subdiag;
  double final_diag = -1 / final_subdiag;
  final_diag = final_diag - super_diagonal[rhs.size() - 2];
  rhs[rhs.size() - 1] = rhs[rhs.size() - 1] - rhs[rhs.size() - 2];
  beta[rhs.size() - 1] = rhs[rhs.size() - 1] / final_diag;
  for (std::size_t i = rhs.size() - 2; i > 0; --i) {
    beta[i] = rhs[i] - super_diagonal[i] * beta[i + 1];
  }
  beta[0] = beta[2] + rhs[0];
}

}  // namespace

CubicBSplines::CubicBSplines(const std::vector<Vector5>& samples, double a, double h) {
  const std::size_t length = samples.size();
  if (length < 5) {
    throw std::invalid_argument("cubic interpolation needs at least 5 samples, not " +
                                std::to_string(length));
  }
  if (!std::isfinite(a) || !(h > 0) || !std::isfinite(h)) {
    throw std::invalid_argument("cubic interpolation needs a finite start and a positive step");
  }
  for (std::size_t i = 0; i < length; ++i) {
    if (!samples[i].allFinite()) {
      throw std::invalid_argument("cubic interpolation: sample " + std::to_string(i) +
                                  " is not finite");
    }
  }
  a_ = a;
  h_inv_ = 1 / h;
  const std::size_t coefficients = length + 2;
  beta_.resize(5 * coefficients);
  std::vector<double> column(length), beta;
  for (Eigen::Index j = 0; j < 5; ++j) {
    for (std::size_t i = 0; i < length; ++i) column[i] = samples[i](j);
    fit_channel(column, h, h_inv_, average_(j), beta);
    for (std::size_t k = 0; k < coefficients; ++k)
      beta_[5 * k + static_cast<std::size_t>(j)] = beta[k];
  }
}

Vector5 CubicBSplines::operator()(double x) const {
  // Boost's operator(): the at most five coefficients whose support holds x.
  const double t = h_inv_ * (x - a_) + 1;
  const std::size_t coefficients = beta_.size() / 5;
  const auto k_min = static_cast<std::size_t>(
      std::max(static_cast<long>(0), boost::math::ltrunc(std::ceil(t - 2))));
  const auto k_max = static_cast<std::size_t>(std::max(
      std::min(static_cast<long>(coefficients - 1), boost::math::ltrunc(std::floor(t + 2))),
      static_cast<long>(0)));
  Vector5 z = average_;
  for (std::size_t k = k_min; k <= k_max; ++k) {
    const double w = b3_spline(t - static_cast<double>(k));
    const double* b = &beta_[5 * k];
    for (Eigen::Index j = 0; j < 5; ++j) z(j) += b[j] * w;
  }
  return z;
}

}  // namespace gaitlab
