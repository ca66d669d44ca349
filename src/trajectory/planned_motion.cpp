#include "trajectory/planned_motion.hpp"

#include <stdexcept>
#include <string>

namespace gaitlab {

PlannedMotion::PlannedMotion(std::array<QuinticFourier, 5> coordinates)
    : coordinates_(std::move(coordinates)),
      basis_(static_cast<int>(coordinates_[0].cosine().size())) {
  for (const QuinticFourier& c : coordinates_) {
    if (c.duration() != coordinates_[0].duration()) {
      throw std::invalid_argument("planned motion: coordinates have different durations");
    }
    if (c.cosine().size() != coordinates_[0].cosine().size()) {
      throw std::invalid_argument("planned motion: coordinates have different Fourier terms");
    }
  }
  if (basis_.fourier_terms() > kMaxFourierTerms) {
    throw std::invalid_argument("planned motion: more than " + std::to_string(kMaxFourierTerms) +
                                " Fourier terms");
  }
  weights_.resize(basis_.size(), 5);
  for (Eigen::Index j = 0; j < 5; ++j) {
    const QuinticFourier& c = coordinates_[j];
    weights_.col(j) =
        quintic_fourier_weights(c.start(), c.end(), c.cosine(), c.sine(), c.duration());
  }
}

KinematicSample PlannedMotion::at(double t) const {
  // Fixed capacity: no heap allocation per call.
  using Buffer = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6 + 2 * kMaxFourierTerms, 1>;
  Buffer v(basis_.size()), d1(basis_.size()), d2(basis_.size());
  const double T = duration();
  basis_.evaluate(t / T, v, d1, d2);
  return {t, weights_.transpose() * v, weights_.transpose() * d1 / T,
          weights_.transpose() * d2 / (T * T)};
}

Kinematics PlannedMotion::sample(int points) const {
  if (points < 2) {
    throw std::invalid_argument("planned motion: need at least 2 sample points, got " +
                                std::to_string(points));
  }
  Kinematics out;
  out.reserve(points);
  for (int i = 0; i < points; ++i) {
    // The last point is tf exactly, not an accumulated sum.
    const double t = i == points - 1 ? duration() : duration() * i / (points - 1);
    out.push_back(at(t));
  }
  return out;
}

}  // namespace gaitlab
