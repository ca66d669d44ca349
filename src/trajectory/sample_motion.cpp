#include "trajectory/sample_motion.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "util/format_double.hpp"

namespace gaitlab {

KinematicSample sample_motion_at(const SampleMotion& m, double t) {
  const double w = 2.0 * std::numbers::pi / m.period;
  KinematicSample s{t, {}, {}, {}};
  for (Eigen::Index j = 0; j < 5; ++j) {
    const double a = m.amplitude(j);
    const double arg = w * t + m.phase(j);
    s.q(j) = std::numbers::pi / 2 + a * (std::sin(arg) - std::sin(m.phase(j)));
    s.qd(j) = a * w * std::cos(arg);
    s.qdd(j) = -a * w * w * std::sin(arg);
  }
  return s;
}

Kinematics sample_motion(const SampleMotion& m) {
  const auto require_positive = [](double v, const char* name) {
    if (!(std::isfinite(v) && v > 0.0)) {
      throw std::invalid_argument(std::string(name) + " must be a positive number");
    }
  };
  require_positive(m.duration, "sample duration");
  require_positive(m.rate, "sample rate");
  require_positive(m.period, "sample period");
  // Bounded before the count is cast: 1e9 s at 100 Hz would be 1e11 rows.
  const double count = std::round(m.duration * m.rate);
  if (!(count >= 1)) throw std::invalid_argument("sample duration * rate must be at least 1");
  if (count > static_cast<double>(kMaxSampleMotionSamples)) {
    throw std::invalid_argument("sample duration * rate = " + format_double(count) +
                                " samples, more than the limit of " +
                                std::to_string(kMaxSampleMotionSamples));
  }
  const long intervals = static_cast<long>(count);
  Kinematics out;
  out.reserve(static_cast<std::size_t>(intervals) + 1);
  // t from the index, not by accumulation, so the last time is exact.
  for (long i = 0; i <= intervals; ++i) out.push_back(sample_motion_at(m, i / m.rate));
  return out;
}

}  // namespace gaitlab
