#include "signal/butterworth.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

#include "util/format_double.hpp"

namespace gaitlab {

Biquad butterworth_lowpass(double cutoff, double rate) {
  if (!(cutoff > 0) || !(rate > 0) || !(cutoff < rate / 2)) {
    throw std::invalid_argument("Butterworth cutoff " + format_double(cutoff) +
                                " Hz must lie between 0 and half the sampling rate (" +
                                format_double(rate / 2) + " Hz)");
  }
  // Analog prototype s^2 + sqrt2 s + 1 at the prewarped frequency, then the
  // bilinear transform s = (1 - z^-1)/(1 + z^-1) * 2 rate.
  const double k = std::tan(std::numbers::pi * cutoff / rate);
  const double k2 = k * k, r2 = std::numbers::sqrt2 * k;
  const double norm = 1.0 / (1.0 + r2 + k2);
  return {k2 * norm, 2.0 * k2 * norm, k2 * norm, 2.0 * (k2 - 1.0) * norm, (1.0 - r2 + k2) * norm};
}

double gain_at(const Biquad& f, double frequency, double rate) {
  const std::complex<double> z1 = std::polar(1.0, -2.0 * std::numbers::pi * frequency / rate);
  const std::complex<double> z2 = z1 * z1;
  return std::abs((f.b0 + f.b1 * z1 + f.b2 * z2) / (1.0 + f.a1 * z1 + f.a2 * z2));
}

double double_pass_cutoff(double cutoff, double rate) {
  const double C = std::pow(std::sqrt(2.0) - 1.0, 0.25);
  return rate / std::numbers::pi * std::atan(std::tan(std::numbers::pi * cutoff / rate) / C);
}

namespace {

// One causal pass in transposed direct form II, started in the steady state
// of the ramp through x[0] and x[1]: a low-pass with DC gain 1 answers
// x_k = x0 + k d with y_k = x_k - tau d, tau its DC group delay in samples
// (sum k b_k / sum b_k - sum k a_k / sum a_k). So neither a constant nor a
// ramp starts a transient, and noise only a small one inside the padding.
void filter_in_place(const Biquad& f, std::vector<double>& x) {
  const double x0 = x[0], d = x.size() > 1 ? x[1] - x[0] : 0.0;
  const double tau =
      (f.b1 + 2 * f.b2) / (f.b0 + f.b1 + f.b2) - (f.a1 + 2 * f.a2) / (1 + f.a1 + f.a2);
  const double y0 = x0 - tau * d, y1 = x0 + d - tau * d;
  double s1 = y0 - f.b0 * x0;
  double s2 = y1 - f.b0 * (x0 + d) - f.b1 * x0 + f.a1 * y0;
  for (double& v : x) {
    const double in = v;
    const double out = f.b0 * in + s1;
    s1 = f.b1 * in - f.a1 * out + s2;
    s2 = f.b2 * in - f.a2 * out;
    v = out;
  }
}

}  // namespace

std::vector<double> filtfilt(const Biquad& filter, std::span<const double> x, std::size_t pad) {
  const std::size_t n = x.size();
  if (n < 2) return {x.begin(), x.end()};
  pad = std::min(pad, n - 1);
  // Odd reflection about each end: 2 x0 - x[k], so slopes continue through.
  std::vector<double> y;
  y.reserve(n + 2 * pad);
  for (std::size_t k = pad; k >= 1; --k) y.push_back(2.0 * x[0] - x[k]);
  y.insert(y.end(), x.begin(), x.end());
  for (std::size_t k = 1; k <= pad; ++k) y.push_back(2.0 * x[n - 1] - x[n - 1 - k]);
  filter_in_place(filter, y);
  std::reverse(y.begin(), y.end());
  filter_in_place(filter, y);
  std::reverse(y.begin(), y.end());
  return {y.begin() + static_cast<std::ptrdiff_t>(pad),
          y.begin() + static_cast<std::ptrdiff_t>(pad + n)};
}

std::vector<double> zero_lag_lowpass(std::span<const double> x, double cutoff, double rate) {
  const Biquad f = butterworth_lowpass(double_pass_cutoff(cutoff, rate), rate);
  const auto pad = static_cast<std::size_t>(std::max(9.0, std::ceil(rate / cutoff)));
  return filtfilt(f, x, pad);
}

}  // namespace gaitlab
