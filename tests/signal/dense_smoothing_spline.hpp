// Test oracle for the smoothing spline, sharing nothing with the banded
// method: penalised least squares over all splines of degree 2m - 1 with
// knots at the samples (a clamped B-spline basis from Eigen's Splines
// module), the penalty integral (f^(m))^2 by Gauss-Legendre quadrature on
// each interval, a dense solve, all in long double. The minimiser over all
// of W^m is the natural spline, which lies in this space, so this is the
// natural smoothing spline. Index units: samples at u = 0 .. n-1. The normal
// equations lose about eps_long_double lambda |penalty| / |gram|: to ~1e-11
// at lambda = 1e5 for n <= 60, the range the tests use.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <unsupported/Eigen/Splines>

namespace gaitlab::test {

struct DenseSplineFit {
  Eigen::VectorXd value, rate, acceleration;  // per sample, per sample^2
  double trace = 0;                           // tr A
  double residual_square = 0;                 // |y - f|^2
  double gcv = 0;                             // n |y - f|^2 / (n - tr A)^2
  // GCVSPL mode 3: |y - f|^2 / n - 2 sigma^2 (n - tr A) / n + sigma^2.
  double mse_estimate(double variance) const {
    const double n = static_cast<double>(value.size());
    return residual_square / n - 2 * variance * (n - trace) / n + variance;
  }
};

class DenseSmoothingSpline {
 public:
  using Real = long double;
  using Matrix = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;
  using Vector = Eigen::Matrix<Real, Eigen::Dynamic, 1>;

  // m = 2 (cubic) or 3 (quintic).
  DenseSmoothingSpline(int n, int m) : n_(n) {
    using Spline = Eigen::Spline<Real, 1>;
    const int p = 2 * m - 1, size = n + p - 1;
    Spline::KnotVectorType knots(n + 2 * p);  // 0 and n-1 repeated p+1 times
    for (int k = 0; k < knots.size(); ++k) knots(k) = std::clamp<Real>(k - p, 0, n - 1);
    for (Matrix& b : basis_) b = Matrix::Zero(n, size);
    for (int k = 0; k < n; ++k) {
      const Eigen::DenseIndex span = Spline::Span(k, p, knots);
      const auto d = Spline::BasisFunctionDerivatives(k, 2, p, knots);
      for (int order = 0; order < 3; ++order) {
        for (int j = 0; j <= p; ++j) basis_[order](k, span - p + j) = d(order, j);
      }
    }
    // Three Gauss-Legendre points per interval: exact to degree 5, and
    // (B_i^(m))^2 has degree 2(m - 1) <= 4.
    const Real node = std::sqrt(Real(3) / 5);
    const std::array<Real, 3> nodes{-node, 0, node}, weights{Real(5) / 9, Real(8) / 9, Real(5) / 9};
    penalty_ = Matrix::Zero(size, size);
    for (int k = 0; k + 1 < n; ++k) {
      for (int q = 0; q < 3; ++q) {
        const Real u = k + (1 + nodes[q]) / 2;
        const Eigen::DenseIndex span = Spline::Span(u, p, knots);
        const auto d = Spline::BasisFunctionDerivatives(u, m, p, knots);
        for (int i = 0; i <= p; ++i) {
          for (int j = 0; j <= p; ++j) {
            penalty_(span - p + i, span - p + j) += weights[q] / 2 * d(m, i) * d(m, j);
          }
        }
      }
    }
    gram_ = basis_[0].transpose() * basis_[0];
  }

  // The fit at lambda (index units: penalty lambda integral (f^(m))^2 du).
  DenseSplineFit operator()(const Eigen::VectorXd& y, double lambda) const {
    const Eigen::LLT<Matrix> system(gram_ + Real(lambda) * penalty_);
    const Vector coefficients = system.solve(basis_[0].transpose() * y.cast<Real>());
    DenseSplineFit fit;
    fit.value = (basis_[0] * coefficients).cast<double>();
    fit.rate = (basis_[1] * coefficients).cast<double>();
    fit.acceleration = (basis_[2] * coefficients).cast<double>();
    const Real trace = system.solve(gram_).trace();  // tr X P^-1 X^T = tr P^-1 X^T X
    const Real residual = (y.cast<Real>() - basis_[0] * coefficients).squaredNorm();
    fit.trace = static_cast<double>(trace);
    fit.residual_square = static_cast<double>(residual);
    fit.gcv = static_cast<double>(n_ * residual / ((n_ - trace) * (n_ - trace)));
    return fit;
  }

 private:
  int n_;
  std::array<Matrix, 3> basis_;  // n x (n + 2m - 2): value, first, second derivative
  Matrix penalty_, gram_;
};

}  // namespace gaitlab::test
