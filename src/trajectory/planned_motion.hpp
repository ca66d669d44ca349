// A planned motion of all five coordinates on [0, tf], each a quintic plus
// Fourier series (the optimizer's output), evaluated exactly at any time.
#pragma once

#include <array>

#include "model/types.hpp"
#include "trajectory/quintic_fourier.hpp"
#include "trajectory/trajectory.hpp"

namespace gaitlab {

class PlannedMotion {
 public:
  // The most Fourier terms a plan may have (the problem definition's limit).
  static constexpr int kMaxFourierTerms = 50;

  // One trajectory per coordinate in q order; all must share one duration
  // and one number of Fourier terms (at most kMaxFourierTerms).
  explicit PlannedMotion(std::array<QuinticFourier, 5> coordinates);

  double duration() const { return coordinates_[0].duration(); }  // tf, s
  const QuinticFourier& coordinate(Eigen::Index link) const { return coordinates_[link]; }

  // Evaluates the basis once for all five coordinates, without allocating:
  // this is what a direct-dynamics replay calls at every right-hand side.
  KinematicSample at(double t) const;
  // `points` samples at t = i tf / (points - 1), i = 0 .. points - 1 (points >= 2).
  Kinematics sample(int points) const;

 private:
  std::array<QuinticFourier, 5> coordinates_;
  QuinticFourierBasis basis_;
  Eigen::Matrix<double, Eigen::Dynamic, 5> weights_;  // basis size x 5
};

}  // namespace gaitlab
