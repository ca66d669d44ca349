#include "signal/differentiation.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "signal/butterworth.hpp"

namespace gaitlab {

Differentiation parse_differentiation(const std::string& name) {
  if (name == "central") return Differentiation::central;
  if (name == "butterworth") return Differentiation::butterworth;
  if (name == "savgol") return Differentiation::savitzky_golay;
  if (name == "spline") return Differentiation::spline;
  throw std::invalid_argument("unknown differentiation '" + name +
                              "' (choices: central, butterworth, savgol, spline)");
}

std::string differentiation_name(Differentiation d) {
  switch (d) {
    case Differentiation::central:
      return "central";
    case Differentiation::butterworth:
      return "butterworth";
    case Differentiation::savitzky_golay:
      return "savgol";
    case Differentiation::spline:
      return "spline";
  }
  return "?";
}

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
  // Least-squares quadratic in the sample index s, fitted at s = 0 .. fit-1.
  Eigen::MatrixXd V(fit, 3);
  for (int s = 0; s < fit; ++s) V.row(s) << 1.0, s, double(s) * s;
  const auto qr = V.colPivHouseholderQr();
  const auto fit_ends = [&](auto sample) {
    Eigen::VectorXd y(fit);
    for (int s = 0; s < fit; ++s) y(s) = sample(s);
    return Eigen::Vector3d(qr.solve(y));
  };
  const Eigen::Vector3d head = fit_ends([&](int s) { return x[s]; });
  const Eigen::Vector3d tail = fit_ends([&](int s) { return x[n - 1 - s]; });  // s counts inwards
  std::vector<double> out;
  out.reserve(n + 2 * count);
  for (int k = count; k >= 1; --k) out.push_back(head(0) - k * head(1) + double(k) * k * head(2));
  out.insert(out.end(), x.begin(), x.end());
  for (int k = 1; k <= count; ++k) out.push_back(tail(0) - k * tail(1) + double(k) * k * tail(2));
  return out;
}

struct Differentiator::Cache {
  // Savitzky-Golay: for each window position relative to the sample
  // (centred inside, shifted at the ends), the rows mapping the window's
  // samples to the fitted polynomial's value, slope and curvature at the sample.
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> savgol;
  // Smoothing spline: K = Q R^-1 Q^T = U diag(k) U^T, and R^-1 Q^T for the
  // second derivatives of a fit.
  Eigen::MatrixXd U;
  Eigen::VectorXd k;
  Eigen::MatrixXd curvature_map;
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
    // Green & Silverman, natural cubic smoothing spline on knots i h, over
    // the signal with its end extensions.
    n = n + 2 * settings.end_extension;
    const int m = n - 2;
    Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(n, m), R = Eigen::MatrixXd::Zero(m, m);
    for (int j = 0; j < m; ++j) {
      Q(j, j) = 1 / h;
      Q(j + 1, j) = -2 / h;
      Q(j + 2, j) = 1 / h;
      R(j, j) = 2 * h / 3;
      if (j + 1 < m) R(j, j + 1) = R(j + 1, j) = h / 6;
    }
    const Eigen::LDLT<Eigen::MatrixXd> R_ldlt(R);
    cache_->curvature_map = R_ldlt.solve(Q.transpose());  // gamma = R^-1 Q^T f
    const Eigen::MatrixXd K = Q * cache_->curvature_map;
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (K + K.transpose()));
    cache_->U = eig.eigenvectors();
    cache_->k = eig.eigenvalues().cwiseMax(0.0);  // PSD; two zeros for lines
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

Derivatives Differentiator::operator()(std::span<const double> x) const {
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
      const std::vector<double> longer = extend_quadratically(x, settings_.end_fit, extension);
      const int n = static_cast<int>(longer.size());
      const Eigen::Map<const Eigen::VectorXd> y(longer.data(), n);
      const Eigen::VectorXd z = cache_->U.transpose() * y;
      const Eigen::VectorXd& k = cache_->k;
      // GCV(lambda) = n |(I - A) y|^2 / (n - tr A)^2, A = (I + lambda K)^-1.
      const auto gcv = [&](double log_lambda) {
        const double lambda = std::pow(10.0, log_lambda);
        double residual = 0, trace = 0;
        for (int i = 0; i < n; ++i) {
          const double shrink = 1 / (1 + lambda * k(i));
          residual += std::pow((1 - shrink) * z(i), 2);
          trace += shrink;
        }
        return n * residual / std::pow(n - trace, 2);
      };
      // lambda k spans 1e-6 .. 1e6 of the largest and smallest nonzero k.
      const double k_max = k.maxCoeff();
      double k_min = k_max;
      for (int i = 0; i < n; ++i) {
        if (k(i) > 1e-12 * k_max) k_min = std::min(k_min, k(i));
      }
      double lo = std::log10(1e-6 / k_max), hi = std::log10(1e6 / k_min);
      // A coarse grid, then golden-section search around its best point.
      const int grid = 60;
      int best = 0;
      double best_value = std::numeric_limits<double>::infinity();
      for (int g = 0; g <= grid; ++g) {
        const double v = gcv(lo + (hi - lo) * g / grid);
        if (v < best_value) {
          best_value = v;
          best = g;
        }
      }
      const double step = (hi - lo) / grid;
      double a = lo + (best - 1) * step, b = lo + (best + 1) * step;
      const double golden = (std::sqrt(5.0) - 1) / 2;
      double c = b - golden * (b - a), e = a + golden * (b - a);
      for (int it = 0; it < 60; ++it) {
        if (gcv(c) < gcv(e)) {
          b = e;
        } else {
          a = c;
        }
        c = b - golden * (b - a);
        e = a + golden * (b - a);
      }
      const double lambda = std::pow(10.0, 0.5 * (a + b));
      const Eigen::VectorXd fit = cache_->U * (z.array() / (1 + lambda * k.array())).matrix();
      Eigen::VectorXd gamma = Eigen::VectorXd::Zero(n);  // natural ends: f'' = 0
      gamma.segment(1, n - 2) = cache_->curvature_map * fit;
      Derivatives d{std::vector<double>(fit.data(), fit.data() + n), std::vector<double>(n),
                    std::vector<double>(gamma.data(), gamma.data() + n)};
      const double h = h_;
      for (int i = 0; i + 1 < n; ++i) {
        d.rate[i] = (fit(i + 1) - fit(i)) / h - h * (2 * gamma(i) + gamma(i + 1)) / 6;
      }
      d.rate[n - 1] = (fit(n - 1) - fit(n - 2)) / h + h * (gamma(n - 2) + 2 * gamma(n - 1)) / 6;
      return trimmed(d, extension, n_);
    }
  }
  throw std::logic_error("unknown differentiation");
}

}  // namespace gaitlab
