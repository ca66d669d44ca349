#include "trajectory/quintic_fourier.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace gaitlab {
namespace {

// Quintic Hermite functions on [0, 1] and their first two derivatives: H_m
// has unit m-th boundary datum (x0, x0', x0'', x1, x1', x1'') and zero others.
struct Hermite {
  double h[6], d1[6], d2[6];
};

Hermite hermite(double s) {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  Hermite r;
  r.h[0] = 1 - 10 * s3 + 15 * s4 - 6 * s5;
  r.h[1] = s - 6 * s3 + 8 * s4 - 3 * s5;
  r.h[2] = 0.5 * (s2 - 3 * s3 + 3 * s4 - s5);
  r.h[3] = 10 * s3 - 15 * s4 + 6 * s5;
  r.h[4] = -4 * s3 + 7 * s4 - 3 * s5;
  r.h[5] = 0.5 * (s3 - 2 * s4 + s5);
  r.d1[0] = -30 * s2 + 60 * s3 - 30 * s4;
  r.d1[1] = 1 - 18 * s2 + 32 * s3 - 15 * s4;
  r.d1[2] = 0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4);
  r.d1[3] = 30 * s2 - 60 * s3 + 30 * s4;
  r.d1[4] = -12 * s2 + 28 * s3 - 15 * s4;
  r.d1[5] = 0.5 * (3 * s2 - 8 * s3 + 5 * s4);
  r.d2[0] = -60 * s + 180 * s2 - 120 * s3;
  r.d2[1] = -36 * s + 96 * s2 - 60 * s3;
  r.d2[2] = 0.5 * (2 - 18 * s + 36 * s2 - 20 * s3);
  r.d2[3] = 60 * s - 180 * s2 + 120 * s3;
  r.d2[4] = -24 * s + 84 * s2 - 60 * s3;
  r.d2[5] = 0.5 * (6 * s - 24 * s2 + 20 * s3);
  return r;
}

}  // namespace

QuinticFourierBasis::QuinticFourierBasis(int fourier_terms) : fourier_terms_(fourier_terms) {
  if (fourier_terms < 0) {
    throw std::invalid_argument("Fourier terms K = " + std::to_string(fourier_terms) +
                                ": must not be negative");
  }
}

void QuinticFourierBasis::evaluate(double tau, double* value, double* d1, double* d2) const {
  const Hermite H = hermite(tau);
  for (int m = 0; m < 6; ++m) {
    value[m] = H.h[m];
    d1[m] = H.d1[m];
    d2[m] = H.d2[m];
  }
  const int K = fourier_terms_;
  for (int k = 1; k <= K; ++k) {
    const double w = 2 * std::numbers::pi * k;
    const double c = std::cos(w * tau), s = std::sin(w * tau);
    // cos(w tau) has boundary data (1, 0, -w^2) at both ends; sin(w tau) has
    // (0, w, 0). Subtract the quintic carrying them.
    const int ic = 6 + (k - 1), is = 6 + K + (k - 1);
    value[ic] = c - (H.h[0] + H.h[3]) + w * w * (H.h[2] + H.h[5]);
    d1[ic] = -w * s - (H.d1[0] + H.d1[3]) + w * w * (H.d1[2] + H.d1[5]);
    d2[ic] = -w * w * c - (H.d2[0] + H.d2[3]) + w * w * (H.d2[2] + H.d2[5]);
    value[is] = s - w * (H.h[1] + H.h[4]);
    d1[is] = w * c - w * (H.d1[1] + H.d1[4]);
    d2[is] = -w * w * s - w * (H.d2[1] + H.d2[4]);
  }
}

Eigen::VectorXd quintic_fourier_weights(const BoundaryState& start, const BoundaryState& end,
                                        const std::vector<double>& cosine,
                                        const std::vector<double>& sine, double duration) {
  if (cosine.size() != sine.size()) {
    throw std::invalid_argument("quintic-Fourier: " + std::to_string(cosine.size()) +
                                " cosine but " + std::to_string(sine.size()) + " sine terms");
  }
  if (!(duration > 0) || !std::isfinite(duration)) {
    throw std::invalid_argument("quintic-Fourier: duration must be positive");
  }
  const int K = static_cast<int>(cosine.size());
  Eigen::VectorXd w(6 + 2 * K);
  const double T = duration;
  w << start.value, start.rate * T, start.acceleration * T * T, end.value, end.rate * T,
      end.acceleration * T * T, Eigen::VectorXd::Zero(2 * K);
  for (int k = 0; k < K; ++k) {
    w(6 + k) = cosine[k];
    w(6 + K + k) = sine[k];
  }
  return w;
}

QuinticFourier::QuinticFourier(const BoundaryState& start, const BoundaryState& end,
                               std::vector<double> cosine, std::vector<double> sine,
                               double duration)
    : start_(start),
      end_(end),
      cosine_(std::move(cosine)),
      sine_(std::move(sine)),
      duration_(duration),
      basis_(static_cast<int>(cosine_.size())),
      weights_(quintic_fourier_weights(start_, end_, cosine_, sine_, duration_)) {}

BoundaryState QuinticFourier::at(double t) const {
  const int n = basis_.size();
  Eigen::VectorXd v(n), d1(n), d2(n);
  basis_.evaluate(t / duration_, v, d1, d2);
  return {weights_.dot(v), weights_.dot(d1) / duration_,
          weights_.dot(d2) / (duration_ * duration_)};
}

}  // namespace gaitlab
