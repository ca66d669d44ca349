// The paper's first step as a nonlinear program (spec: "The paper's first
// step"): from upright rest to touchdown at the desired speed, joint angles
// parameterized by quintic plus Fourier series, torques by inverse dynamics,
// cost by Simpson's rule, constraints on every quadrature node. Assembled
// from named parts so that configs vary the problem without code changes.
#pragma once

#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "model/five_link_model.hpp"
#include "model/link_trig.hpp"
#include "optim/coordinate_weights.hpp"
#include "optim/nlp_problem.hpp"
#include "trajectory/planned_motion.hpp"

namespace gaitlab {

enum class PerformanceIndex {
  torque_squared_per_distance,  // (1/d) int sum T^2 dt   (the paper's, default)
  torque_squared,               // int sum T^2 dt
  absolute_work_per_distance,   // (1/d) int sum |T_m w_m| dt, |P| smoothed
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

inline constexpr double kRadPerDeg = std::numbers::pi / 180;

struct Range {
  double lower;
  double upper;
};

// The search box (docs/optimizer.md, "Decision vector"). Angles in rad.
struct SearchBounds {
  Range duration{0.2, 1.5};                                 // tf, s
  Range terminal_angle{20 * kRadPerDeg, 160 * kRadPerDeg};  // th1..th4 at tf, rad
  Range terminal_rate{-20.0, 20.0};                         // thd1..thd4 at tf, rad/s
  Range acceleration{-300.0, 300.0};                        // thdd1..thdd4 at 0 and tf, rad/s^2
  Range fourier{-0.5, 0.5};                                 // a_ik, b_ik, rad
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
  SearchBounds bounds;
};

// Throws std::invalid_argument naming the setting for a definition that
// cannot be solved as posed (odd N, empty range, v <= 0, L1 + L2 != L3 + L4).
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

  // A rough step as the first start: straight legs at touchdown with a 25 deg
  // inverted V, stance leg turning at the speed's rate, tf = 0.6 s (or the
  // fixed tf), accelerations and Fourier coefficients zero; clipped to bounds.
  std::vector<double> nominal_start() const;

 private:
  int free_coordinates() const { return 4; }  // th1..th4; th6 is held at 90 deg
  int nodes() const { return definition_.intervals + 1; }

  FiveLinkModel model_;
  FirstStepDefinition definition_;
  QuinticFourierBasis basis_;
  std::array<CoordinateWeights, 5> coordinates_;
  int tf_variable_ = -1;
  std::vector<std::string> names_;
  std::vector<std::string> equality_names_;
  std::vector<double> lower_, upper_;
  int constraint_points() const {
    return definition_.intervals * definition_.constraint_refinement - 1;
  }

  // Basis functions and tau-derivatives at the nodes: rows nodes, columns
  // basis size; the basis at the interior path-constraint points; and
  // Simpson's weights for a unit interval.
  Eigen::MatrixXd basis_value_, basis_d1_, basis_d2_;
  Eigen::MatrixXd constraint_basis_;

  Eigen::VectorXd simpson_unit_;
};

}  // namespace gaitlab
