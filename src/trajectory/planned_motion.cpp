#include "trajectory/planned_motion.hpp"

#include <stdexcept>
#include <string>

namespace gaitlab {

PlannedMotion::PlannedMotion(std::array<QuinticFourier, 5> coordinates)
    : coordinates_(std::move(coordinates)) {
  for (const QuinticFourier& c : coordinates_) {
    if (c.duration() != coordinates_[0].duration()) {
      throw std::invalid_argument("planned motion: coordinates have different durations");
    }
  }
}

KinematicSample PlannedMotion::at(double t) const {
  KinematicSample s{t, {}, {}, {}};
  for (Eigen::Index j = 0; j < 5; ++j) {
    const BoundaryState b = coordinates_[j].at(t);
    s.q(j) = b.value;
    s.qd(j) = b.rate;
    s.qdd(j) = b.acceleration;
  }
  return s;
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
