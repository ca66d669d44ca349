// The paper's first step as a nonlinear program (spec: "The paper's first
// step"): from upright rest to touchdown at the desired speed, joint angles
// parameterized by quintic plus Fourier series, torques by inverse dynamics,
// cost by Simpson's rule, constraints on every quadrature node. Optionally
// followed by the paper's periodic continuation: n steady steps on the other
// leg that return to the first step's terminal state (docs/reproduction.md).
// Assembled from named parts so that configs (and the named problem presets)
// vary the problem without code changes.
#pragma once

#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "model/five_link_model.hpp"
#include "model/link_trig.hpp"
#include "model/units.hpp"
#include "optim/coordinate_weights.hpp"
#include "optim/nlp_problem.hpp"
#include "optim/step_segment.hpp"
#include "trajectory/planned_motion.hpp"

namespace gaitlab {

enum class PerformanceIndex {
  torque_squared_per_distance,     // (1/d) int sum T^2 dt   (the paper's, default)
  torque_squared,                  // int sum T^2 dt
  absolute_work_per_distance,      // (1/d) int sum |T_m w_m| dt, |P| smoothed
  torque_squared_per_duration,     // (1/tf) int sum T^2 dt
  torque_squared_per_step_length,  // (1/X2(tf)) int sum T^2 dt
};
// How constraint 1 (hip speed = v) holds inside the steady steps.
enum class SteadySpeed {
  mean,           // step length / duration = v (an equality)
  least_squares,  // weight * int (dX1/dt - v)^2 dt added to the cost
};
// Where the optional hip-height bound applies.
enum class HipHeightBound {
  none,
  touchdown,  // at tf only
  path,       // at every path-constraint point of every step and at tf
};
enum class Touchdown {
  ankle_velocity,     // swing-ankle velocity (x and y) zero at tf (spec)
  vertical_velocity,  // only its vertical component zero
  none,               // position only (Y1 = 0)
};
enum class HipCondition {
  horizontal_speed,  // dX1/dt = v at tf (spec)
  velocity_vector,   // hip velocity = (v, 0) at tf
};
enum class Clearance {
  ankle,          // Y1 >= 0 (spec)
  ankle_and_toe,  // and the swing toe's height >= 0
};

PerformanceIndex parse_performance_index(const std::string& name);
std::string performance_index_name(PerformanceIndex i);
Touchdown parse_touchdown(const std::string& name);
std::string touchdown_name(Touchdown t);
HipCondition parse_hip_condition(const std::string& name);
std::string hip_condition_name(HipCondition h);
Clearance parse_clearance(const std::string& name);
std::string clearance_name(Clearance c);
SteadySpeed parse_steady_speed(const std::string& name);
std::string steady_speed_name(SteadySpeed s);
HipHeightBound parse_hip_height_bound(const std::string& name);
std::string hip_height_bound_name(HipHeightBound h);

struct Range {
  double lower;
  double upper;
};

// The search box (docs/optimizer.md, "The problem": its decision vector).
// Angles in rad.
struct SearchBounds {
  Range duration{0.2, 1.5};                                 // tf, s
  Range terminal_angle{20 * kRadPerDeg, 160 * kRadPerDeg};  // th1..th4 at tf, rad
  Range terminal_rate{-20.0, 20.0};                         // thd1..thd4 at tf, rad/s
  Range acceleration{-300.0, 300.0};                        // thdd1..thdd4 at 0 and tf, rad/s^2
  Range fourier{-0.5, 0.5};                                 // a_ik, b_ik, rad
};

// |T_j| <= limit_j along the path and at both ends of every step.
struct TorqueLimits {
  Vector5 limit;        // T order (T1, T2, T3, T4, T6)
  bool per_kg = false;  // N m per kg of the model's total mass; else N m
};

// The stance foot on the ground (docs/optimizer.md, "Ground contact"): the
// foot's geometry and mu come from the model's parameters (heel0, L0, mu).
struct ContactBounds {
  double min_normal_force = 0.05;  // body weights: Fy at least this, the foot stays down
};

struct FirstStepDefinition {
  double speed = 2.3;     // v, m/s: the hip's speed at touchdown
  int fourier_terms = 2;  // K
  int intervals = 100;    // N, even: Simpson intervals, the path constraints' nodes
  // Path-constraint points per quadrature interval: 1 checks the nodes only;
  // r > 1 adds r - 1 points inside each interval (docs/optimizer.md).
  int constraint_refinement = 1;
  PerformanceIndex index = PerformanceIndex::torque_squared_per_distance;
  double power_smoothing = 1.0;  // W: |P| ~ sqrt(P^2 + s^2) - s (work index only)
  Touchdown touchdown = Touchdown::ankle_velocity;
  HipCondition hip = HipCondition::horizontal_speed;
  Clearance clearance = Clearance::ankle;
  std::optional<double> fixed_duration;  // tf, s; free when empty
  double min_hip_travel = 0.05;          // m: d >= this (keeps J = E/d defined)
  double constraint_tolerance = 1e-6;    // m, rad, m/s alike
  // The first step's initial accelerations thdd1..thdd4(0): free, or held at 0.
  bool zero_initial_accelerations = false;
  HipHeightBound hip_height_bound = HipHeightBound::none;
  double min_hip_height = 0.85;  // fraction of the stance leg's length L1 + L2
  // The periodic continuation: n steady steps (0: the first step alone).
  int steady_steps = 0;
  SteadySpeed steady_speed = SteadySpeed::mean;
  double steady_speed_weight = 1e4;  // N^2 m s / (m/s)^2 per unit of J: least_squares only
  // Physiological bounds (docs/optimizer.md, "Physiological bounds and plausibility"), each
  // off when empty; they hold in every step of the problem.
  std::optional<TorqueLimits> torque_limits;
  std::optional<double> max_foot_height;   // m: the swing ankle's and toe's height on the path
  std::optional<Range> swing_thigh_range;  // rad: th3 on the path; an infinite end is open
  // The stance foot's reaction within what a foot on the ground supplies,
  // at both ends and every path point of every step; off when empty.
  std::optional<ContactBounds> contact;
  SearchBounds bounds;
};

// The limits in N m per joint, T order (per kg: times the model's mass).
Vector5 torque_limits_in_newton_metres(const TorqueLimits& limits, const FiveLinkModel& model);

// Throws std::invalid_argument naming the setting for a definition that
// cannot be solved as posed (odd N, empty range, v <= 0, L1 + L2 != L3 + L4,
// a continuation on asymmetric legs or without a foot at rest at touchdown).
void validate(const FirstStepDefinition& definition, const FiveLinkModel& model);

class FirstStepProblem final : public NlpProblem {
 public:
  FirstStepProblem(FiveLinkModel model, FirstStepDefinition definition);

  const FiveLinkModel& model() const { return model_; }
  const FirstStepDefinition& definition() const { return definition_; }

  std::size_t dimension() const override { return names_.size(); }
  std::size_t equality_count() const override { return equality_names_.size(); }
  std::size_t inequality_count() const override;
  const std::vector<double>& lower_bounds() const override { return lower_; }
  const std::vector<double>& upper_bounds() const override { return upper_; }
  const std::vector<std::string>& variable_names() const override { return names_; }
  double constraint_tolerance() const override { return definition_.constraint_tolerance; }
  bool has_gradients() const override { return true; }
  void evaluate(std::span<const double> x, bool gradients, NlpEvaluation& out) const override;

  // Names of the terminal equality constraints, in order ("Y1(tf)", ...).
  const std::vector<std::string>& equality_names() const { return equality_names_; }
  // What inequality i constrains, e.g. "Y1 >= 0 at t = 0.41 s" (x gives tf).
  std::string inequality_name(std::size_t i, std::span<const double> x) const;

  double duration(std::span<const double> x) const;
  PlannedMotion motion(std::span<const double> x) const;

  // The continuation's steady step (steady_steps > 0 only): its duration and
  // motion in its own frame (stance foot at the origin, the first step's
  // swing leg now the stance leg, t from its touchdown).
  bool has_steady_step() const { return steady_.has_value(); }
  double steady_duration(std::span<const double> x) const;
  PlannedMotion steady_motion(std::span<const double> x) const;

  // A step's part of the cost's numerator, for reports.
  struct StepBreakdown {
    double energy;  // the index's integral over the step, e.g. int sum T^2 dt
  };
  StepBreakdown first_step_breakdown(std::span<const double> x) const;
  StepBreakdown steady_step_breakdown(std::span<const double> x) const;

  // A rough step as the first start: straight legs at touchdown with a 25 deg
  // inverted V, stance leg turning at the speed's rate, tf = 0.6 s (or the
  // fixed tf), accelerations and Fourier coefficients zero; clipped to bounds.
  std::vector<double> nominal_start() const;

 private:
  // Inequalities at tf: the knees (and the toe), the hip height.
  std::size_t terminal_inequalities() const;

  // evaluate()'s parts (first_step_problem.cpp): the touchdown state, then
  // values, then derivatives, as Crocoddyl's calc / calcDiff.
  struct TerminalState;
  struct Normalization;
  TerminalState terminal_state(std::span<const double> x) const;
  void append_terminal_inequalities(const TerminalState& end, std::vector<double>& g) const;
  Normalization normalization(std::span<const double> x, const TerminalState& end) const;
  double cost(const Normalization& norm, const StepSegment::Integrals& first,
              const StepSegment::Integrals& steady) const;
  void terminal_equalities(std::span<const double> x, const TerminalState& end,
                           std::vector<double>& h) const;
  void cost_gradient(const Normalization& norm, const StepSegment::Integrals& first,
                     const StepSegment::Integrals& steady, NlpEvaluation& out) const;
  void terminal_equality_jacobian(const TerminalState& end, NlpEvaluation& out) const;
  void terminal_inequality_jacobian(const TerminalState& end, NlpEvaluation& out) const;
  // The decision variable of the first step's boundary weight m of coordinate j.
  int boundary_variable(Eigen::Index j, int m) const;

  FiveLinkModel model_;
  FirstStepDefinition definition_;
  std::vector<std::string> names_;
  std::vector<std::string> equality_names_;
  std::vector<double> lower_, upper_;
  std::optional<StepSegment> first_;   // always set after construction
  std::optional<StepSegment> steady_;  // with steady_steps > 0
  int tf_variable_ = -1;
};

}  // namespace gaitlab
