// Open-loop replay of a planned motion: the plan's torques (exact, or sampled
// like a measurement) drive the model from the plan's initial state, and the
// simulated motion is compared with the plan: the direct-dynamics approach's
// drift made visible.
#pragma once

#include <array>
#include <optional>

#include "integrators/simulation.hpp"
#include "integrators/torque_input.hpp"
#include "trajectory/planned_motion.hpp"

namespace gaitlab {

enum class ReplayInput {
  exact,    // inverse dynamics of the plan at every right-hand side evaluation
  sampled,  // the plan's torques sampled at sample_rate, then interpolated
};
ReplayInput parse_replay_input(const std::string& name);  // "exact", "sampled"
std::string replay_input_name(ReplayInput i);

struct ReplaySettings {
  ReplayInput input = ReplayInput::exact;
  double sample_rate = 100;  // Hz, for sampled input
  Interpolation interpolation = Interpolation::cubic;
  int output_points = 201;  // equally spaced over [0, tf]
  IntegratorSettings integrator;
  EventSettings events;       // stop_on gets touchdown's end regardless
  FeedbackSettings feedback;  // none: open loop
};

// The simulation minus the plan at each output sample.
struct ReplayDeviation {
  std::vector<double> t;
  std::vector<Vector5> angle;        // rad, q order
  std::vector<Vector2> hip;          // m
  std::vector<Vector2> swing_ankle;  // m
};

inline constexpr std::array<double, 3> kDeviationThresholdsDeg{1.0, 5.0, 10.0};

struct ReplayResult {
  SimulationResult simulation;
  ReplayDeviation deviation;
  // When the largest joint-angle deviation first exceeds 1, 5, 10 deg
  // (interpolated between samples); empty if it never does.
  std::array<std::optional<double>, 3> first_exceeds;
  double max_angle_deviation = 0;           // rad, over joints and samples
  double final_angle_deviation = 0;         // rad, at the last sample reached
  std::optional<FeedbackSummary> feedback;  // closed loop only
};

// Replays `plan` on `model`: the torques of settings.input drive the model
// from the plan's initial state.
ReplayResult replay(const FiveLinkModel& model, const PlannedMotion& plan,
                    const ReplaySettings& settings);

// The general form, for sensitivity studies: `input` drives `simulated` (a
// perturbed model, say) from (q0, qd0), and the deviation is measured
// against the plan on `planned` (the nominal model). settings.input and its
// sampling are not used: the input is given.
struct ReplayCase {
  const FiveLinkModel& planned;
  const FiveLinkModel& simulated;
  const TorqueInput& input;
  Vector5 q0;
  Vector5 qd0;
};
ReplayResult replay(const ReplayCase& c, const PlannedMotion& plan, const ReplaySettings& settings);

// What integration alone contributes to a replay's deviation: the exact-input
// replay of the plan (whose true deviation is zero: the torques are the
// plan's own inverse dynamics) at the settings, and at rtol and atol divided
// by `factor`. Both run to tf whatever stops the settings name (a floor is
// measured over the whole step).
struct NumericalFloor {
  double factor = 100;
  double final_deviation = 0;  // rad, at the settings
  double max_deviation = 0;
  double tight_final_deviation = 0;  // rad, at the tightened settings
  double tight_max_deviation = 0;
};
NumericalFloor numerical_floor(const FiveLinkModel& model, const PlannedMotion& plan,
                               const ReplaySettings& settings, double factor = 100);

// The largest joint-angle difference (rad) between two runs of one case at
// the output samples both reached: against a run at tightened tolerances,
// an estimate of `run`'s integration error.
double angle_difference(const ReplayResult& run, const ReplayResult& other);

// The deviation of a trajectory simulated on `simulated` from the plan on
// `planned`: angles, and the hip and swing ankle each in its own model.
ReplayDeviation deviation_from_plan(const FiveLinkModel& planned, const FiveLinkModel& simulated,
                                    const PlannedMotion& plan, const Trajectory& trajectory);

}  // namespace gaitlab
