#include "optim/problem_presets.hpp"

#include <stdexcept>

namespace gaitlab {
namespace {

FirstStepDefinition spec() { return {}; }

template <auto Change>
FirstStepDefinition changed() {
  FirstStepDefinition d;
  Change(d);
  return d;
}

void periodic(FirstStepDefinition& d, int steps) {
  d.steady_steps = steps;
  d.steady_speed = SteadySpeed::mean;
}

// The default reading with a step a human could take (docs/optimizer.md,
// "Physiological bounds"): the toe above the ground, the swing foot no
// higher than 0.40 m, the swing thigh from 35 deg behind to 50 deg in front
// of vertical, each joint's |T| within running's peaks plus a margin, per
// kg (T order: stance ankle, stance knee, swing hip, swing knee, stance
// hip), and the stance foot on the ground ("Ground contact"). Its speed is
// the fastest of the paper's 0.1 m/s grid with a feasible first step from
// rest under these bounds, 1.8 m/s (the paper's 2.3 m/s needs the centre
// of pressure behind the heel).
inline constexpr double kPhysiologicalSpeed = 1.8;

void physiological(FirstStepDefinition& d) {
  d.speed = kPhysiologicalSpeed;
  d.hip = HipCondition::velocity_vector;
  d.hip_height_bound = HipHeightBound::path;
  d.clearance = Clearance::ankle_and_toe;
  d.max_foot_height = 0.40;
  d.swing_thigh_range = Range{55 * kRadPerDeg, 140 * kRadPerDeg};
  d.torque_limits = TorqueLimits{Vector5(3.5, 3.0, 2.0, 1.2, 3.0), true};
  d.contact = ContactBounds{};
}

constexpr ProblemPreset kPresets[] = {
    {"spec", "the spec's first step, read literally (the cost ends at touchdown)", spec},
    {"velocity_vector", "terminal hip velocity (v, 0) instead of horizontal speed v",
     changed<[](FirstStepDefinition& d) { d.hip = HipCondition::velocity_vector; }>},
    {"vertical_touchdown", "touchdown: only the swing ankle's vertical velocity zero",
     changed<[](FirstStepDefinition& d) { d.touchdown = Touchdown::vertical_velocity; }>},
    {"position_touchdown", "touchdown: the swing ankle's position only (Y1 = 0)",
     changed<[](FirstStepDefinition& d) { d.touchdown = Touchdown::none; }>},
    {"unnormalized", "cost int sum T^2 dt, not divided by the distance",
     changed<[](FirstStepDefinition& d) { d.index = PerformanceIndex::torque_squared; }>},
    {"per_duration", "cost divided by tf instead of the hip's travel",
     changed<[](FirstStepDefinition& d) {
       d.index = PerformanceIndex::torque_squared_per_duration;
     }>},
    {"per_step_length", "cost divided by the step length X2(tf) instead of the hip's travel",
     changed<[](FirstStepDefinition& d) {
       d.index = PerformanceIndex::torque_squared_per_step_length;
     }>},
    {"zero_initial_accelerations", "initial accelerations thdd1..4(0) held at zero",
     changed<[](FirstStepDefinition& d) { d.zero_initial_accelerations = true; }>},
    {"hip_height_touchdown", "hip at least 85 % of leg length at touchdown",
     changed<[](FirstStepDefinition& d) { d.hip_height_bound = HipHeightBound::touchdown; }>},
    {"hip_height_path", "hip at least 85 % of leg length throughout the step",
     changed<[](FirstStepDefinition& d) { d.hip_height_bound = HipHeightBound::path; }>},
    {"velocity_vector_hip_height_path", "velocity_vector and hip_height_path together",
     changed<[](FirstStepDefinition& d) {
       d.hip = HipCondition::velocity_vector;
       d.hip_height_bound = HipHeightBound::path;
     }>},
    {"periodic1", "paper's continuation: one steady step, mean speed v, cost over both steps",
     changed<[](FirstStepDefinition& d) { periodic(d, 1); }>},
    {"periodic3", "paper's continuation: three steady steps, mean speed v",
     changed<[](FirstStepDefinition& d) { periodic(d, 3); }>},
    {"periodic1_least_squares",
     "one steady step, its hip speed held near v by a least-squares penalty",
     changed<[](FirstStepDefinition& d) {
       d.steady_steps = 1;
       d.steady_speed = SteadySpeed::least_squares;
     }>},
    {"periodic3_least_squares", "three steady steps, least-squares speed penalty",
     changed<[](FirstStepDefinition& d) {
       d.steady_steps = 3;
       d.steady_speed = SteadySpeed::least_squares;
     }>},
    {"periodic1_hip_height_path", "periodic1 with the hip at least 85 % of leg length throughout",
     changed<[](FirstStepDefinition& d) {
       periodic(d, 1);
       d.hip_height_bound = HipHeightBound::path;
     }>},
    {"periodic3_least_squares_hip_height_path",
     "periodic3_least_squares with the hip at least 85 % of leg length throughout",
     changed<[](FirstStepDefinition& d) {
       d.steady_steps = 3;
       d.steady_speed = SteadySpeed::least_squares;
       d.hip_height_bound = HipHeightBound::path;
     }>},
    {"physiological",
     "velocity_vector_hip_height_path with toe clearance, swing-foot height, thigh range and "
     "per-joint torque limits per kg from the gait literature",
     changed<[](FirstStepDefinition& d) { physiological(d); }>},
    {"physiological_periodic1", "physiological with the paper's continuation (one steady step)",
     changed<[](FirstStepDefinition& d) {
       physiological(d);
       periodic(d, 1);
     }>},
};

}  // namespace

std::span<const ProblemPreset> problem_presets() { return kPresets; }

FirstStepDefinition problem_preset(const std::string& name) {
  std::string known;
  for (const ProblemPreset& p : kPresets) {
    if (name == p.name) return p.definition();
    known += (known.empty() ? "" : ", ") + std::string(p.name);
  }
  throw std::invalid_argument("unknown problem '" + name + "' (choices: " + known + ")");
}

}  // namespace gaitlab
