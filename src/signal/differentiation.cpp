#include "signal/differentiation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "parallel/parallel_for.hpp"
#include "signal/butterworth.hpp"
#include "util/named_values.hpp"

#include "util/format_double.hpp"

namespace gaitlab {

namespace {
constexpr Named<Differentiation> kMethods[] = {{Differentiation::central, "central"},
                                               {Differentiation::butterworth, "butterworth"},
                                               {Differentiation::savitzky_golay, "savgol"},
                                               {Differentiation::spline, "spline"}};
}  // namespace

Differentiation parse_differentiation(const std::string& name) {
  return parse_named(kMethods, name, "differentiation");
}
std::string differentiation_name(Differentiation d) { return name_of(kMethods, d); }

Derivatives central_differences(std::span<const double> x, double h) {
  const std::size_t n = x.size();
  if (n < 4) throw std::invalid_argument("differentiation needs at least 4 samples");
  Derivatives d{{x.begin(), x.end()}, std::vector<double>(n), std::vector<double>(n)};
  for (std::size_t i = 1; i + 1 < n; ++i) {
    d.rate[i] = (x[i + 1] - x[i - 1]) / (2 * h);
    d.acceleration[i] = (x[i + 1] - 2 * x[i] + x[i - 1]) / (h * h);
  }
  // One-sided, second order: exact for quadratics like the interior formulas.
  d.rate[0] = (-3 * x[0] + 4 * x[1] - x[2]) / (2 * h);
  d.rate[n - 1] = (3 * x[n - 1] - 4 * x[n - 2] + x[n - 3]) / (2 * h);
  d.acceleration[0] = (2 * x[0] - 5 * x[1] + 4 * x[2] - x[3]) / (h * h);
  d.acceleration[n - 1] = (2 * x[n - 1] - 5 * x[n - 2] + 4 * x[n - 3] - x[n - 4]) / (h * h);
  return d;
}

std::vector<double> extend_quadratically(std::span<const double> x, int fit, int count) {
  const int n = static_cast<int>(x.size());
  fit = std::min(fit, n);
  if (fit < 3) throw std::invalid_argument("quadratic extension needs at least 3 samples");
  // The quadratic x_end + b s + c s^2 in the sample index s (0 at the end
  // sample, counting inwards), least squares over s = 1 .. fit-1: it passes
  // through the end sample itself, so the extension joins the data with no
  // step, and leaves it with the data's fitted slope and curvature.
  Eigen::MatrixXd V(fit - 1, 2);
  for (int s = 1; s < fit; ++s) V.row(s - 1) << s, double(s) * s;
  const auto qr = V.colPivHouseholderQr();
  const auto fit_end = [&](auto sample) {
    Eigen::VectorXd y(fit - 1);
    for (int s = 1; s < fit; ++s) y(s - 1) = sample(s) - sample(0);
    return Eigen::Vector2d(qr.solve(y));
  };
  const Eigen::Vector2d head = fit_end([&](int s) { return x[s]; });
  const Eigen::Vector2d tail = fit_end([&](int s) { return x[n - 1 - s]; });
  std::vector<double> out;
  out.reserve(n + 2 * count);
  for (int k = count; k >= 1; --k) out.push_back(x[0] - k * head(0) + double(k) * k * head(1));
  out.insert(out.end(), x.begin(), x.end());
  for (int k = 1; k <= count; ++k) {
    out.push_back(x[n - 1] - k * tail(0) + double(k) * k * tail(1));
  }
  return out;
}

struct Differentiator::Cache {
  // Savitzky-Golay: for each window position relative to the sample
  // (centred inside, shifted at the ends), the rows mapping the window's
  // samples to the fitted polynomial's value, slope and curvature at the sample.
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> savgol;
  std::unique_ptr<SmoothingSpline> spline;
};

namespace {

// Fits of degree p to w = 2m + 1 samples at offsets s = -a .. w - 1 - a from
// the evaluation point, in units of h: rows value, d/ds, d2/ds2 at s = 0.
Eigen::Matrix<double, 3, Eigen::Dynamic> savgol_rows(int w, int p, int a) {
  Eigen::MatrixXd V(w, p + 1);
  for (int r = 0; r < w; ++r) {
    const double s = r - a;
    double power = 1;
    for (int c = 0; c <= p; ++c, power *= s) V(r, c) = power;
  }
  const Eigen::MatrixXd coefficients =
      V.colPivHouseholderQr().solve(Eigen::MatrixXd::Identity(w, w));
  Eigen::Matrix<double, 3, Eigen::Dynamic> rows(3, w);
  rows.row(0) = coefficients.row(0);
  rows.row(1) = p >= 1 ? Eigen::RowVectorXd(coefficients.row(1)) : Eigen::RowVectorXd::Zero(w);
  rows.row(2) = p >= 2 ? Eigen::RowVectorXd(2 * coefficients.row(2)) : Eigen::RowVectorXd::Zero(w);
  return rows;
}

}  // namespace

Differentiator::Differentiator(int n, double h, Differentiation method,
                               const DifferentiationSettings& settings)
    : n_(n), h_(h), method_(method), settings_(settings), cache_(std::make_unique<Cache>()) {
  if (n < 4) throw std::invalid_argument("differentiation needs at least 4 samples");
  if (!(h > 0)) throw std::invalid_argument("sample spacing must be positive");
  if (method == Differentiation::butterworth) {
    // The user's cutoff, before the double-pass correction moves it.
    if (!(settings.cutoff > 0) || !(settings.cutoff < 0.5 / h)) {
      throw std::invalid_argument("Butterworth cutoff " + format_double(settings.cutoff) +
                                  " Hz must lie between 0 and half the sampling rate (" +
                                  format_double(0.5 / h) + " Hz)");
    }
    butterworth_lowpass(double_pass_cutoff(settings.cutoff, 1 / h), 1 / h);  // validates
  }
  if (method == Differentiation::savitzky_golay) {
    const int w = settings.savgol_window, p = settings.savgol_order;
    if (w < 3 || w % 2 == 0 || w > n) {
      throw std::invalid_argument("Savitzky-Golay window must be odd, at least 3 and at most the " +
                                  std::to_string(n) + " samples");
    }
    if (p < 2 || p >= w) {
      throw std::invalid_argument(
          "Savitzky-Golay order must be at least 2 (for accelerations) "
          "and below the window");
    }
    for (int a = 0; a < w; ++a) cache_->savgol.push_back(savgol_rows(w, p, a));
  }
  if (settings.end_extension < 0 || (settings.end_extension > 0 && settings.end_fit < 3)) {
    throw std::invalid_argument("end extension must not be negative and fit at least 3 samples");
  }
  if (method == Differentiation::spline) {
    SmoothingSplineSettings spline = settings.spline;
    // The known-variance criterion's variance comes with each signal; a
    // placeholder lets the spline check the rest now.
    if (spline.criterion == SplineCriterion::known_variance) spline.noise_variance = 1;
    cache_->spline = std::make_unique<SmoothingSpline>(n, h, spline);
  }
}

Differentiator::~Differentiator() = default;
Differentiator::Differentiator(Differentiator&&) noexcept = default;

namespace {

// The middle n samples of an estimate made on an extended signal.
Derivatives trimmed(const Derivatives& d, int count, int n) {
  const auto middle = [&](const std::vector<double>& v) {
    return std::vector<double>(v.begin() + count, v.begin() + count + n);
  };
  return {middle(d.value), middle(d.rate), middle(d.acceleration)};
}

}  // namespace

Derivatives Differentiator::operator()(std::span<const double> x, double noise_variance) const {
  if (static_cast<int>(x.size()) != n_) {
    throw std::invalid_argument("signal has " + std::to_string(x.size()) +
                                " samples, the differentiator " + std::to_string(n_));
  }
  const int extension = settings_.end_extension;
  switch (method_) {
    case Differentiation::central:
      return central_differences(x, h_);
    case Differentiation::butterworth: {
      const std::vector<double> longer = extend_quadratically(x, settings_.end_fit, extension);
      const std::vector<double> smooth = zero_lag_lowpass(longer, settings_.cutoff, 1 / h_);
      return trimmed(central_differences(smooth, h_), extension, n_);
    }
    case Differentiation::savitzky_golay: {
      const int w = settings_.savgol_window, half = w / 2;
      Derivatives d{std::vector<double>(n_), std::vector<double>(n_), std::vector<double>(n_)};
      for (int i = 0; i < n_; ++i) {
        const int first = std::clamp(i - half, 0, n_ - w);  // window inside the signal
        const Eigen::Map<const Eigen::VectorXd> window(x.data() + first, w);
        const Eigen::Vector3d fit = cache_->savgol[i - first] * window;
        d.value[i] = fit(0);
        d.rate[i] = fit(1) / h_;
        d.acceleration[i] = fit(2) / (h_ * h_);
      }
      return d;
    }
    case Differentiation::spline: {
      // On the samples as they are, as GCVSPL does: extrapolated samples
      // carry no noise, so GCV would read them as evidence of less noise
      // and under-smooth (docs/studies.md, "Differentiators").
      SmoothingSplineFit fit = cache_->spline->fit(x, noise_variance);
      return {std::move(fit.value), std::move(fit.rate), std::move(fit.acceleration)};
    }
  }
  throw std::logic_error("unknown differentiation");
}

AngleDerivatives differentiate_angles(const Differentiator& differentiate,
                                      std::span<const Vector5> angles, double noise_variance,
                                      unsigned threads) {
  const std::size_t n = angles.size();
  AngleDerivatives out{std::vector<Vector5>(n), std::vector<Vector5>(n), std::vector<Vector5>(n)};
  // Each joint writes only its own component of every sample.
  parallel_for(5, threads, [&](std::size_t joint) {
    const auto j = static_cast<Eigen::Index>(joint);
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = angles[i](j);
    const Derivatives d = differentiate(x, noise_variance);
    for (std::size_t i = 0; i < n; ++i) {
      out.q[i](j) = d.value[i];
      out.qd[i](j) = d.rate[i];
      out.qdd[i](j) = d.acceleration[i];
    }
  });
  return out;
}

}  // namespace gaitlab
