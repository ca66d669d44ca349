// What `gaitlab sensitivity` reports of a plan (docs/sensitivity.md): along
// the replay of its torques (exact or sampled), the singular values of
// Phi(t, 0), the finite-time Lyapunov exponent ln(sigma_1) / t, the most
// amplified initial direction, and each parameter's effect on the angles
// per 1 % change, at the end and at each event of the replay, ranked.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "integrators/replay.hpp"
#include "integrators/sensitivity.hpp"

namespace gaitlab {

// A parameter's effect at one time: each angle's change (deg) per 1 % of the
// parameter (model, gain) or of the joint's RMS torque (bias).
struct ParameterEffect {
  std::string parameter;
  std::string at;  // "end" or an event's name
  double t = 0;
  Vector5 deg_per_percent = Vector5::Zero();
  double largest = 0;      // max_j |deg_per_percent_j|
  Eigen::Index joint = 0;  // where (q order)
};

struct SensitivityReport {
  ReplayResult replay;    // the run linearised, at the replay settings
  SensitivityResult run;  // CVODES, at the replay's output times and events
  std::vector<std::array<double, 10>> singular_values;  // of Phi, per output time
  std::vector<double> ftle;                             // 1/s, ln(sigma_1) / t (0 at t = 0)
  StateVector amplified_direction;       // right singular vector 1 at the end (unit norm)
  std::vector<ParameterEffect> effects;  // at the end, ranked by `largest`, then per event
  Vector5 torque_rms = Vector5::Zero();
};

// Sensitivities along `settings`' replay of `plan` on `model`, to the end of
// the replay (touchdown, or where a stop-on event ended it).
SensitivityReport sensitivity_report(const FiveLinkModel& model, const PlannedMotion& plan,
                                     const ReplaySettings& settings, const LinearSettings& linear);

}  // namespace gaitlab
