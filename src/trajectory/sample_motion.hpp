// A smooth analytic test motion with exact derivatives, for demos and for
// tests that need kinematics whose rates and accelerations carry no
// differentiation error (docs/model.md, "The sample motion").
#pragma once

#include "model/types.hpp"
#include "trajectory/trajectory.hpp"

namespace gaitlab {

// th_j(t) = pi/2 + A_j [sin(w t + phi_j) - sin(phi_j)],  w = 2 pi / period,
// so every link starts upright (90 deg) and each swings with its own
// amplitude and phase; thd and thdd are the exact derivatives.
struct SampleMotion {
  double duration = 1.0;  // s, time span sampled
  double rate = 100.0;    // Hz, samples per second (duration * rate + 1 rows)
  double period = 1.0;    // s, of the sinusoids
  // rad, q order. Defaults (15, 20, 25, 30, 5) deg: a stance leg that
  // leans forward, a swing leg that swings and a trunk that sways.
  Vector5 amplitude = (Vector5() << 0.2617993877991494, 0.3490658503988659, 0.4363323129985824,
                       0.5235987755982988, 0.0872664625997165)
                          .finished();
  // rad, q order. Defaults (0, 45, 90, 135, 180) deg.
  Vector5 phase = (Vector5() << 0.0, 0.7853981633974483, 1.5707963267948966, 2.356194490192345,
                   3.141592653589793)
                      .finished();
};

// The motion at time t (any t, not only sample times).
KinematicSample sample_motion_at(const SampleMotion& motion, double t);

// The most rows sample_motion writes (10 million: ~1.6 GB of CSV).
inline constexpr long kMaxSampleMotionSamples = 10'000'000;

// The motion sampled at t = i / rate, i = 0 .. round(duration * rate).
// Throws std::invalid_argument when duration, rate or period is not positive
// and finite, or when duration * rate exceeds kMaxSampleMotionSamples.
Kinematics sample_motion(const SampleMotion& motion);

}  // namespace gaitlab
