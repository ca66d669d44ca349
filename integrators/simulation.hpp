// A direct-dynamics run: the model driven by a torque input from an initial
// state, sampled at output times, with every event on the way. A CVODE
// failure (the model collapsing, too much work) ends the run with its reason;
// it is a result, never an exception.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "integrators/ode_integrator.hpp"
#include "integrators/walker_ode.hpp"
#include "trajectory/trajectory.hpp"

namespace gaitlab {

struct SimulationSettings {
  IntegratorSettings integrator;
  EventSettings events;
  // Increasing; the first is the start time. The last is where the run
  // ends unless an event stops it first.
  std::vector<double> output_times;
  // When set, reaching the last output time records a touchdown event there
  // (a plan's planned touchdown).
  bool planned_touchdown = false;
  // A closed loop around the input (integrators/feedback.hpp), or none. With
  // a delay, steps are kept no longer than the delay, so that the delayed
  // state is always in the run's history, and end at the breaking points
  // t0 + k d (k <= 5), where the solution's derivatives jump.
  FeedbackLoop* feedback = nullptr;
  // With feedback: integrate the deviation from the loop's plan, z = x -
  // x_plan(t), with the error weighed on x (integrators/deviation_ode.hpp),
  // or x itself (false). An unexcited loop then takes a few steps instead of
  // hundreds; a noisy input's transients still set them (docs/feedback.md).
  bool deviation_coordinates = true;
};

struct Event {
  EventKind kind;
  double t;
  Vector5 q;
  Vector5 qd;
};

enum class SimulationStatus {
  completed,           // reached the last output time
  stopped_by_event,    // an event in stop_on ended it
  integrator_failure,  // CVODE gave up; `message` says why
  diverged,            // the state or its accelerations left the doubles (inf, NaN)
};
std::string simulation_status_name(SimulationStatus s);

struct SimulationResult {
  SimulationStatus status = SimulationStatus::completed;
  std::string message;
  // One sample per output time reached, plus the stopping event's state when
  // one ended the run. Torques are the applied ones, accelerations computed.
  Trajectory trajectory;
  // With feedback, per sample: the controller's correction (before
  // saturation) and which joints the torque limit held.
  std::vector<Vector5> feedback_torque;
  std::vector<std::array<bool, 5>> saturated;
  std::vector<Event> events;
  IntegratorStats stats;
  double seconds = 0;  // wall time
};

// Throws std::invalid_argument for output times that are empty or do not
// increase, or that leave the input's time range.
SimulationResult simulate(const FiveLinkModel& model, const TorqueInput& input, const Vector5& q0,
                          const Vector5& qd0, const SimulationSettings& settings);

// n equally spaced times from t0 to t1 inclusive (the last exactly t1).
std::vector<double> equally_spaced(double t0, double t1, int n);

}  // namespace gaitlab
