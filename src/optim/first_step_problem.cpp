#include "optim/first_step_problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "model/dynamics.hpp"
#include "model/kinematics.hpp"
#include "model/leg_swap.hpp"
#include "model/link_trig.hpp"
#include "trajectory/quadrature.hpp"
#include "util/named_values.hpp"

namespace gaitlab {
namespace {

constexpr double kUpright = std::numbers::pi / 2;

constexpr Named<PerformanceIndex> kIndices[] = {
    {PerformanceIndex::torque_squared_per_distance, "torque_squared_per_distance"},
    {PerformanceIndex::torque_squared, "torque_squared"},
    {PerformanceIndex::absolute_work_per_distance, "absolute_work_per_distance"},
    {PerformanceIndex::torque_squared_per_duration, "torque_squared_per_duration"},
    {PerformanceIndex::torque_squared_per_step_length, "torque_squared_per_step_length"}};
constexpr Named<Touchdown> kTouchdowns[] = {{Touchdown::ankle_velocity, "ankle_velocity"},
                                            {Touchdown::vertical_velocity, "vertical_velocity"},
                                            {Touchdown::none, "none"}};
constexpr Named<HipCondition> kHips[] = {{HipCondition::horizontal_speed, "horizontal_speed"},
                                         {HipCondition::velocity_vector, "velocity_vector"}};
constexpr Named<Clearance> kClearances[] = {{Clearance::ankle, "ankle"},
                                            {Clearance::ankle_and_toe, "ankle_and_toe"}};
constexpr Named<SteadySpeed> kSteadySpeeds[] = {{SteadySpeed::mean, "mean"},
                                                {SteadySpeed::least_squares, "least_squares"}};
constexpr Named<HipHeightBound> kHipHeights[] = {{HipHeightBound::none, "none"},
                                                 {HipHeightBound::touchdown, "touchdown"},
                                                 {HipHeightBound::path, "path"}};

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}

void require_range(const Range& r, const char* name) {
  require(std::isfinite(r.lower) && std::isfinite(r.upper) && r.lower <= r.upper,
          std::string(name) + ": lower bound must not exceed upper bound");
}

}  // namespace

PerformanceIndex parse_performance_index(const std::string& n) {
  return parse_named(kIndices, n, "performance index");
}
std::string performance_index_name(PerformanceIndex i) { return name_of(kIndices, i); }
Touchdown parse_touchdown(const std::string& n) {
  return parse_named(kTouchdowns, n, "touchdown condition");
}
std::string touchdown_name(Touchdown t) { return name_of(kTouchdowns, t); }
HipCondition parse_hip_condition(const std::string& n) {
  return parse_named(kHips, n, "hip condition");
}
std::string hip_condition_name(HipCondition h) { return name_of(kHips, h); }
Clearance parse_clearance(const std::string& n) { return parse_named(kClearances, n, "clearance"); }
std::string clearance_name(Clearance c) { return name_of(kClearances, c); }
SteadySpeed parse_steady_speed(const std::string& n) {
  return parse_named(kSteadySpeeds, n, "steady speed condition");
}
std::string steady_speed_name(SteadySpeed s) { return name_of(kSteadySpeeds, s); }
HipHeightBound parse_hip_height_bound(const std::string& n) {
  return parse_named(kHipHeights, n, "hip height bound");
}
std::string hip_height_bound_name(HipHeightBound h) { return name_of(kHipHeights, h); }

void validate(const FirstStepDefinition& d, const FiveLinkModel& model) {
  require(std::isfinite(d.speed) && d.speed > 0, "speed must be a positive number (m/s)");
  require(d.fourier_terms >= 0 && d.fourier_terms <= 50, "fourier-terms K must be in 0..50");
  require(d.intervals >= 2 && d.intervals % 2 == 0,
          "intervals N must be even and at least 2 (Simpson's rule)");
  require(d.constraint_refinement >= 1 && d.constraint_refinement <= 100,
          "constraint-refinement must be in 1..100");
  require(d.power_smoothing > 0, "power-smoothing must be positive (W)");
  require(d.min_hip_travel > 0, "min-hip-travel must be positive (m)");
  require(d.constraint_tolerance > 0, "constraint-tolerance must be positive");
  require_range(d.bounds.duration, "tf bounds");
  require(d.bounds.duration.lower > 0, "tf bounds: lower bound must be positive (s)");
  require_range(d.bounds.terminal_angle, "terminal angle bounds");
  require_range(d.bounds.terminal_rate, "terminal rate bounds");
  require_range(d.bounds.acceleration, "acceleration bounds");
  require_range(d.bounds.fourier, "Fourier coefficient bounds");
  if (d.fixed_duration) {
    require(std::isfinite(*d.fixed_duration) && *d.fixed_duration > 0,
            "fixed tf must be a positive number (s)");
  }
  require(d.min_hip_height > 0 && d.min_hip_height < 1,
          "min-hip-height must be a fraction of the leg length in (0, 1)");
  require(d.steady_steps >= 0 && d.steady_steps <= 1000, "steady-steps must be in 0..1000");
  require(std::isfinite(d.steady_speed_weight) && d.steady_speed_weight > 0,
          "steady-speed-weight must be positive");
  if (d.torque_limits) {
    require(d.torque_limits->limit.allFinite() && d.torque_limits->limit.minCoeff() > 0,
            "torque limits must be positive and finite (N m or N m/kg)");
  }
  if (d.contact) {
    require(d.contact->min_normal_force >= 0 && d.contact->min_normal_force < 1,
            "min-normal-force must be a fraction of body weight in [0, 1)");
  }
  if (d.max_foot_height) {
    require(std::isfinite(*d.max_foot_height) && *d.max_foot_height > 0,
            "max-foot-height must be a positive height (m)");
  }
  if (d.swing_thigh_range) {
    const Range& r = *d.swing_thigh_range;
    require(!std::isnan(r.lower) && !std::isnan(r.upper) && r.lower < r.upper &&
                (std::isfinite(r.lower) || std::isfinite(r.upper)),
            "swing thigh range: needs LOWER < UPPER, at least one of them finite (deg)");
  }
  const ModelParameters& p = model.parameters();
  require(std::abs(p.L1 + p.L2 - (p.L3 + p.L4)) <= 1e-12 * (p.L1 + p.L2),
          "the first step starts with both feet at the origin, which needs model.L1 + model.L2 "
          "= model.L3 + model.L4");
  if (d.steady_steps > 0) {
    // The steady step starts from the leg-swapped touchdown state: the swap
    // describes the same body only for mirror-image legs, and the new stance
    // foot must be at rest there.
    const std::string asymmetry = leg_asymmetry(p);
    require(asymmetry.empty(), "steady-steps > 0 needs mirror-image legs: " + asymmetry);
    require(d.touchdown == Touchdown::ankle_velocity,
            "steady-steps > 0 needs touchdown = ankle_velocity (the new stance foot at rest)");
  }
}

Vector5 torque_limits_in_newton_metres(const TorqueLimits& limits, const FiveLinkModel& model) {
  return limits.per_kg ? Vector5(limits.limit * model.total_mass()) : limits.limit;
}

namespace {

// The first step's coordinates: at t = 0 every angle is 90 deg at rest
// (spec); per free coordinate thdd(0) (unless held at zero), th(tf),
// thd(tf), thdd(tf), a_1..a_K, b_1..b_K from x. `add` appends a variable and
// returns its index.
template <typename Add>
std::array<CoordinateWeights, 5> first_step_coordinates(const FirstStepDefinition& d, Add add) {
  const int K = d.fourier_terms, nb = 6 + 2 * K;
  std::array<CoordinateWeights, 5> c;
  for (Eigen::Index j = 0; j < kFreeCoordinates; ++j) {
    const std::string n = std::to_string(kLinkNumber[j]);
    std::vector<WeightSource> s(nb);
    s[0] = {-1, kUpright, 0};
    s[1] = {-1, 0.0, 1};
    s[2] = d.zero_initial_accelerations
               ? WeightSource{-1, 0.0, 2}
               : WeightSource{add("thdd" + n + "(0)", d.bounds.acceleration), 0, 2};
    s[3] = {add("th" + n + "(tf)", d.bounds.terminal_angle), 0, 0};
    s[4] = {add("thd" + n + "(tf)", d.bounds.terminal_rate), 0, 1};
    s[5] = {add("thdd" + n + "(tf)", d.bounds.acceleration), 0, 2};
    for (int k = 0; k < K; ++k)
      s[6 + k] = {add("a" + n + "," + std::to_string(k + 1), d.bounds.fourier), 0, 0};
    for (int k = 0; k < K; ++k)
      s[6 + K + k] = {add("b" + n + "," + std::to_string(k + 1), d.bounds.fourier), 0, 0};
    c[j] = CoordinateWeights(std::move(s));
  }
  return c;
}

// The HAT is held upright in every step (constraint 2).
CoordinateWeights upright_hat(int fourier_terms) {
  std::vector<WeightSource> hat(6 + 2 * fourier_terms);
  hat[0] = {-1, kUpright, 0};
  hat[3] = {-1, kUpright, 0};
  for (int m : {1, 4}) hat[m].tf_power = 1;
  for (int m : {2, 5}) hat[m].tf_power = 2;
  return CoordinateWeights(std::move(hat));
}

// The steady step: it starts in the leg-swapped touchdown state of the
// first step and ends in that touchdown state itself, so every later step
// repeats it (periodic by construction); its accelerations at both ends,
// Fourier coefficients and duration are its own ("s:" variables).
template <typename Add>
std::array<CoordinateWeights, 5> steady_step_coordinates(
    const FirstStepDefinition& d, const std::array<CoordinateWeights, 5>& first, Add add) {
  const int K = d.fourier_terms, nb = 6 + 2 * K;
  std::array<CoordinateWeights, 5> c;
  for (Eigen::Index j = 0; j < kFreeCoordinates; ++j) {
    const std::string n = std::to_string(kLinkNumber[j]);
    const std::vector<WeightSource>& from = first[swapped_coordinate(j)].sources();
    const std::vector<WeightSource>& to = first[j].sources();
    std::vector<WeightSource> s(nb);
    s[0] = {from[3].variable, 0, 0};
    s[1] = {from[4].variable, 0, 1};
    s[2] = {add("s:thdd" + n + "(0)", d.bounds.acceleration), 0, 2};
    s[3] = {to[3].variable, 0, 0};
    s[4] = {to[4].variable, 0, 1};
    s[5] = {add("s:thdd" + n + "(T)", d.bounds.acceleration), 0, 2};
    for (int k = 0; k < K; ++k)
      s[6 + k] = {add("s:a" + n + "," + std::to_string(k + 1), d.bounds.fourier), 0, 0};
    for (int k = 0; k < K; ++k)
      s[6 + K + k] = {add("s:b" + n + "," + std::to_string(k + 1), d.bounds.fourier), 0, 0};
    c[j] = CoordinateWeights(std::move(s));
  }
  c[kLink6] = upright_hat(K);
  return c;
}

SegmentSettings segment_settings(const FirstStepDefinition& d, const ModelParameters& p) {
  SegmentSettings s;
  s.fourier_terms = d.fourier_terms;
  s.intervals = d.intervals;
  s.constraint_refinement = d.constraint_refinement;
  s.absolute_work = d.index == PerformanceIndex::absolute_work_per_distance;
  s.power_smoothing = d.power_smoothing;
  s.toe_clearance = d.clearance == Clearance::ankle_and_toe;
  if (d.hip_height_bound == HipHeightBound::path)
    s.min_hip_height = d.min_hip_height * (p.L1 + p.L2);
  s.max_foot_height = d.max_foot_height;
  if (d.swing_thigh_range) {
    if (std::isfinite(d.swing_thigh_range->lower)) s.min_thigh_angle = d.swing_thigh_range->lower;
    if (std::isfinite(d.swing_thigh_range->upper)) s.max_thigh_angle = d.swing_thigh_range->upper;
  }
  return s;
}

}  // namespace

FirstStepProblem::FirstStepProblem(FiveLinkModel model, FirstStepDefinition definition)
    : model_(std::move(model)), definition_(std::move(definition)) {
  validate(definition_, model_);
  const FirstStepDefinition& d = definition_;
  const auto add = [&](const std::string& name, const Range& r) {
    names_.push_back(name);
    lower_.push_back(r.lower);
    upper_.push_back(r.upper);
    return static_cast<int>(names_.size()) - 1;
  };
  std::array<CoordinateWeights, 5> first = first_step_coordinates(d, add);
  first[kLink6] = upright_hat(d.fourier_terms);
  if (!d.fixed_duration) tf_variable_ = add("tf", d.bounds.duration);
  SegmentSettings settings = segment_settings(d, model_.parameters());
  if (d.torque_limits)
    settings.torque_limit = torque_limits_in_newton_metres(*d.torque_limits, model_);
  // The steady step stands on the other foot, the same by leg symmetry.
  if (d.contact) settings.contact = stance_contact_limits(model_, d.contact->min_normal_force);
  if (d.steady_steps > 0) {
    std::array<CoordinateWeights, 5> steady = steady_step_coordinates(d, first, add);
    const int duration = add("s:T", d.bounds.duration);
    SegmentSettings steady_settings = settings;
    if (d.steady_speed == SteadySpeed::least_squares) steady_settings.tracked_speed = d.speed;
    steady_.emplace(model_, steady_settings, std::move(steady), duration, 0.0);
  }
  first_.emplace(model_, settings, std::move(first), tf_variable_, d.fixed_duration.value_or(0.0));

  equality_names_.push_back("Y1(tf)");
  if (d.touchdown == Touchdown::ankle_velocity) equality_names_.push_back("ankle vx(tf)");
  if (d.touchdown != Touchdown::none) equality_names_.push_back("ankle vy(tf)");
  equality_names_.push_back("hip vx(tf) - v");
  if (d.hip == HipCondition::velocity_vector) equality_names_.push_back("hip vy(tf)");
  if (steady_ && d.steady_speed == SteadySpeed::mean) {
    equality_names_.push_back("steady step length - v T");
  }
}

// Inequalities, in order: the first step's path points (StepSegment); at tf
// th1 - th2, th4 - th3 (and -toe height), since the open-interval
// constraints hold at tf by continuity (Y1 >= 0 there is the touchdown
// equality), and the hip-height bound; the steady step's path points; last
// the hip travel. The steady step's ends are the touchdown state and its
// swap, so the terminal rows cover them too.
std::size_t FirstStepProblem::terminal_inequalities() const {
  return 2 + (definition_.clearance == Clearance::ankle_and_toe ? 1 : 0) +
         (definition_.hip_height_bound != HipHeightBound::none ? 1 : 0);
}

std::size_t FirstStepProblem::inequality_count() const {
  return first_->inequality_count() + terminal_inequalities() +
         (steady_ ? steady_->inequality_count() : 0) + 1;
}

std::string FirstStepProblem::inequality_name(std::size_t i, std::span<const double> x) const {
  if (i == inequality_count() - 1) return "hip travel X1(tf) >= min-hip-travel";
  const std::size_t path = first_->inequality_count();
  if (i < path) return first_->inequality_name(i, duration(x));
  if (i < path + terminal_inequalities()) {
    std::vector<const char*> kinds{"th2 >= th1", "th3 >= th4"};
    if (definition_.clearance == Clearance::ankle_and_toe) kinds.push_back("toe height >= 0");
    if (definition_.hip_height_bound != HipHeightBound::none)
      kinds.push_back("hip height >= minimum");
    return std::string(kinds[i - path]) + " at tf";
  }
  return "steady step: " +
         steady_->inequality_name(i - path - terminal_inequalities(), steady_duration(x));
}

double FirstStepProblem::duration(std::span<const double> x) const { return first_->duration(x); }

PlannedMotion FirstStepProblem::motion(std::span<const double> x) const {
  return first_->motion(x);
}

double FirstStepProblem::steady_duration(std::span<const double> x) const {
  if (!steady_) throw std::logic_error("steady_duration: the problem has no steady step");
  return steady_->duration(x);
}

PlannedMotion FirstStepProblem::steady_motion(std::span<const double> x) const {
  if (!steady_) throw std::logic_error("steady_motion: the problem has no steady step");
  return steady_->motion(x);
}

std::vector<double> FirstStepProblem::nominal_start() const {
  const double lean = radians(25.0);
  const ModelParameters& p = model_.parameters();
  // A straight stance leg at 90 - lean deg moves the hip forward at
  // -L thd cos(lean); the swing leg mirrors it with its foot on the ground.
  const double stance_rate = -definition_.speed / ((p.L1 + p.L2) * std::cos(lean));
  std::vector<double> x(dimension(), 0.0);
  for (Eigen::Index j = 0; j < kFreeCoordinates; ++j) {
    const std::vector<WeightSource>& s = first_->coordinate(j).sources();
    const bool stance = j == kLink1 || j == kLink2;
    x[s[3].variable] = stance ? kUpright - lean : kUpright + lean;
    x[s[4].variable] = stance ? stance_rate : 0.0;
  }
  if (tf_variable_ >= 0) x[tf_variable_] = 0.6;
  // The steady step covers the step length 2 L sin(lean) at the speed.
  if (steady_)
    x[steady_->duration_variable()] = 2 * (p.L1 + p.L2) * std::sin(lean) / definition_.speed;
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lower_[i], upper_[i]);
  return x;
}

// The first step's state at touchdown and the kinematics the terminal
// conditions and the cost's distances need.
struct FirstStepProblem::TerminalState {
  Vector5 q, qd;  // th(tf), thd(tf): exactly the boundary weights (the Fourier part vanishes there)
  ChainPoint hip, ankle;
  Eigen::Matrix<double, 2, 5> J_hip, J_ankle;  // dH/dq, dA2/dq (m/rad)
  double travel;                               // d = X1(tf) - X1(0), m
  double step_length;                          // X2(tf) = A2.x, m
};

// The cost's denominator and its dependence on the touchdown angles and
// the durations.
struct FirstStepProblem::Normalization {
  double value = 1;
  Eigen::Matrix<double, 1, 5> d_angles = Eigen::Matrix<double, 1, 5>::Zero();
  double d_tf = 0;
  double d_steady_duration = 0;
};

FirstStepProblem::StepBreakdown FirstStepProblem::first_step_breakdown(
    std::span<const double> x) const {
  NlpEvaluation scratch;
  StepSegment::Integrals integrals;
  first_->evaluate(x, false, static_cast<int>(dimension()), integrals, scratch);
  return {integrals.energy};
}

FirstStepProblem::StepBreakdown FirstStepProblem::steady_step_breakdown(
    std::span<const double> x) const {
  if (!steady_) throw std::logic_error("steady_step_breakdown: the problem has no steady step");
  NlpEvaluation scratch;
  StepSegment::Integrals integrals;
  steady_->evaluate(x, false, static_cast<int>(dimension()), integrals, scratch);
  return {integrals.energy};
}

// Crocoddyl's calc / calcDiff order: every value, then every derivative.
// Each segment is a sub-model whose evaluate() gives its own integrals and
// path constraints, with their derivatives when asked.
void FirstStepProblem::evaluate(std::span<const double> x, bool gradients,
                                NlpEvaluation& out) const {
  const int dim = static_cast<int>(dimension());
  const TerminalState end = terminal_state(x);

  // Values. The inequalities in inequality_name()'s order: each segment
  // appends its path constraints (with gradients, their rows too), so the
  // terminal rows are reserved before the steady step's.
  StepSegment::Integrals first, steady;
  out.inequality.clear();
  out.inequality_jacobian.clear();
  first_->evaluate(x, gradients, dim, first, out);
  append_terminal_inequalities(end, out.inequality);
  if (gradients) out.inequality_jacobian.resize(out.inequality.size() * dim, 0.0);
  if (steady_) steady_->evaluate(x, gradients, dim, steady, out);
  out.inequality.push_back(definition_.min_hip_travel - end.travel);  // the hip travel, last
  const Normalization norm = normalization(x, end);
  out.cost = cost(norm, first, steady);
  terminal_equalities(x, end, out.equality);
  if (!gradients) return;

  // Derivatives.
  cost_gradient(norm, first, steady, out);
  terminal_equality_jacobian(end, out);
  terminal_inequality_jacobian(end, out);
}

FirstStepProblem::TerminalState FirstStepProblem::terminal_state(std::span<const double> x) const {
  TerminalState end;
  end.q = first_->end_angles(x);
  end.qd = first_->end_rates(x);
  end.hip = hip_point(model_);
  end.ankle = swing_ankle_point(model_);
  end.J_hip = jacobian(end.hip, end.q);
  end.J_ankle = jacobian(end.ankle, end.q);
  const Vector5 q0 = Vector5::Constant(kUpright);
  end.travel = position(end.hip, end.q).x() - position(end.hip, q0).x();
  end.step_length = position(end.ankle, end.q).x();
  return end;
}

// The inequalities at tf (g <= 0): th2 >= th1 and th3 >= th4 (constraint
// 3; spec, "The paper's first step", by continuity from 0 < t < tf), and
// when enabled the toe T2 = A2 + L5 (sin th4, -cos th4) above the ground
// (spec, "Generalized coordinates") and the hip above its minimum.
void FirstStepProblem::append_terminal_inequalities(const TerminalState& end,
                                                    std::vector<double>& g) const {
  const FirstStepDefinition& d = definition_;
  const ModelParameters& p = model_.parameters();
  const Vector5& qf = end.q;
  g.push_back(qf(kLink1) - qf(kLink2));
  g.push_back(qf(kLink4) - qf(kLink3));
  if (d.clearance == Clearance::ankle_and_toe) {
    g.push_back(-(position(end.ankle, qf).y() - p.L5 * std::cos(qf(kLink4))));
  }
  if (d.hip_height_bound != HipHeightBound::none) {
    const double min_hip_height = d.min_hip_height * (p.L1 + p.L2);
    g.push_back(min_hip_height - position(end.hip, qf).y());
  }
}

// The cost's denominator D_1 + n D_s: 1, the durations tf + n T, the step
// lengths (1 + n) X2(tf), or the distances d + n X2(tf) (spec, "The paper's
// first step": J = E / d; with steady steps the paper's Simulation section:
// "the total energy consumption of all steps divided by the distance
// travelled"). Each distance is clamped below at min-hip-travel, so J stays
// finite and positive on the infeasible side of the hip-travel constraint.
FirstStepProblem::Normalization FirstStepProblem::normalization(std::span<const double> x,
                                                                const TerminalState& end) const {
  const FirstStepDefinition& d = definition_;
  const double n = d.steady_steps;
  Normalization norm;
  switch (d.index) {
    case PerformanceIndex::torque_squared:
      break;
    case PerformanceIndex::torque_squared_per_duration:
      norm.value = duration(x) + (steady_ ? n * steady_->duration(x) : 0.0);
      norm.d_tf = 1;
      norm.d_steady_duration = n;
      break;
    case PerformanceIndex::torque_squared_per_step_length:
      norm.value = (1 + n) * std::max(end.step_length, d.min_hip_travel);
      if (end.step_length > d.min_hip_travel) norm.d_angles = (1 + n) * end.J_ankle.row(0);
      break;
    case PerformanceIndex::torque_squared_per_distance:
    case PerformanceIndex::absolute_work_per_distance:
      norm.value = std::max(end.travel, d.min_hip_travel);
      if (end.travel > d.min_hip_travel) norm.d_angles = end.J_hip.row(0);
      if (steady_) {
        norm.value += n * std::max(end.step_length, d.min_hip_travel);
        if (end.step_length > d.min_hip_travel) norm.d_angles += n * end.J_ankle.row(0);
      }
      break;
  }
  return norm;
}

// J = (E_1 + n E_s + n w S) / (D_1 + n D_s): E each step's integral of
// paper eq. 1, S the steady step's speed error integral when constraint 1
// is read as least squares.
double FirstStepProblem::cost(const Normalization& norm, const StepSegment::Integrals& first,
                              const StepSegment::Integrals& steady) const {
  const FirstStepDefinition& d = definition_;
  const double n = d.steady_steps;
  const double weight = d.steady_speed_weight;
  const bool tracking = steady_ && d.steady_speed == SteadySpeed::least_squares;
  const double numerator = first.energy + (steady_ ? n * steady.energy : 0.0) +
                           (tracking ? n * weight * steady.speed_error : 0.0);
  return numerator / norm.value;
}

// Touchdown at tf (spec, "The paper's first step"): Y1 = 0 and the swing
// ankle's velocity zero (constraint 5 as the spec reads it, or a part of
// it), the hip's speed dX1/dt = v (or its velocity (v, 0)); with mean-speed
// steady steps, constraint 1 as step length = v T.
void FirstStepProblem::terminal_equalities(std::span<const double> x, const TerminalState& end,
                                           std::vector<double>& h) const {
  const FirstStepDefinition& d = definition_;
  const Vector2 v_hip = end.J_hip * end.qd, v_ankle = end.J_ankle * end.qd;
  h.clear();
  h.push_back(position(end.ankle, end.q).y());
  if (d.touchdown == Touchdown::ankle_velocity) h.push_back(v_ankle.x());
  if (d.touchdown != Touchdown::none) h.push_back(v_ankle.y());
  h.push_back(v_hip.x() - d.speed);
  if (d.hip == HipCondition::velocity_vector) h.push_back(v_hip.y());
  if (steady_ && d.steady_speed == SteadySpeed::mean) {
    h.push_back(end.step_length - d.speed * steady_->duration(x));
  }
}

int FirstStepProblem::boundary_variable(Eigen::Index j, int m) const {
  return first_->coordinate(j).sources()[m].variable;
}

// dJ/dx by the quotient rule: the numerator's gradient over D, minus J dD/dx
// / D, D depending on th(tf) (weight 3) and the durations.
void FirstStepProblem::cost_gradient(const Normalization& norm, const StepSegment::Integrals& first,
                                     const StepSegment::Integrals& steady,
                                     NlpEvaluation& out) const {
  const FirstStepDefinition& d = definition_;
  const int dim = static_cast<int>(dimension());
  const double n = d.steady_steps;
  const double weight = d.steady_speed_weight;
  const bool tracking = steady_ && d.steady_speed == SteadySpeed::least_squares;
  out.cost_gradient = first.d_energy;
  if (steady_) {
    for (int k = 0; k < dim; ++k) {
      out.cost_gradient[k] += n * steady.d_energy[k];
      if (tracking) out.cost_gradient[k] += n * weight * steady.d_speed_error[k];
    }
  }
  for (double& g : out.cost_gradient) g /= norm.value;
  for (Eigen::Index j = 0; j < kFreeCoordinates; ++j) {
    out.cost_gradient[boundary_variable(j, 3)] -= out.cost * norm.d_angles(j) / norm.value;
  }
  if (tf_variable_ >= 0) out.cost_gradient[tf_variable_] -= out.cost * norm.d_tf / norm.value;
  if (steady_) {
    out.cost_gradient[steady_->duration_variable()] -=
        out.cost * norm.d_steady_duration / norm.value;
  }
}

// The touchdown equalities' rows: functions of th(tf) (weight 3) and
// thd(tf) (weight 4), the mean-speed row also of the steady duration.
void FirstStepProblem::terminal_equality_jacobian(const TerminalState& end,
                                                  NlpEvaluation& out) const {
  const FirstStepDefinition& d = definition_;
  const int dim = static_cast<int>(dimension());
  const Eigen::Matrix<double, 2, 5>& J_hip = end.J_hip;
  const Eigen::Matrix<double, 2, 5>& J_ankle = end.J_ankle;
  out.equality_jacobian.assign(equality_count() * dim, 0.0);
  const Eigen::Matrix<double, 2, 5> dv_hip = velocity_angle_derivative(end.hip, end.q, end.qd);
  const Eigen::Matrix<double, 2, 5> dv_ankle = velocity_angle_derivative(end.ankle, end.q, end.qd);
  std::size_t row = 0;
  const auto terminal_row = [&](const Eigen::Matrix<double, 1, 5>& d_angle,
                                const Eigen::Matrix<double, 1, 5>& d_rate) {
    double* r = &out.equality_jacobian[row++ * dim];
    for (Eigen::Index j = 0; j < kFreeCoordinates; ++j) {
      r[boundary_variable(j, 3)] += d_angle(j);
      r[boundary_variable(j, 4)] += d_rate(j);
    }
    return r;
  };
  const Eigen::Matrix<double, 1, 5> zero = Eigen::Matrix<double, 1, 5>::Zero();
  terminal_row(J_ankle.row(1), zero);
  if (d.touchdown == Touchdown::ankle_velocity) terminal_row(dv_ankle.row(0), J_ankle.row(0));
  if (d.touchdown != Touchdown::none) terminal_row(dv_ankle.row(1), J_ankle.row(1));
  terminal_row(dv_hip.row(0), J_hip.row(0));
  if (d.hip == HipCondition::velocity_vector) terminal_row(dv_hip.row(1), J_hip.row(1));
  if (steady_ && d.steady_speed == SteadySpeed::mean) {
    terminal_row(J_ankle.row(0), zero)[steady_->duration_variable()] -= d.speed;
  }
}

// The rows of the inequalities at tf and of the hip travel: functions of
// the terminal angles (weight 3) alone.
void FirstStepProblem::terminal_inequality_jacobian(const TerminalState& end,
                                                    NlpEvaluation& out) const {
  const FirstStepDefinition& d = definition_;
  const int dim = static_cast<int>(dimension());
  const ModelParameters& p = model_.parameters();
  std::size_t row = first_->inequality_count();
  const auto final_row = [&](const Eigen::Matrix<double, 1, 5>& dg_dqf) {
    double* r = &out.inequality_jacobian[row++ * dim];
    for (Eigen::Index j = 0; j < kFreeCoordinates; ++j) r[boundary_variable(j, 3)] += dg_dqf(j);
  };
  const Eigen::Matrix<double, 1, 5> zero = Eigen::Matrix<double, 1, 5>::Zero();
  Eigen::Matrix<double, 1, 5> g = zero;
  g(kLink1) = 1;
  g(kLink2) = -1;
  final_row(g);
  g = zero;
  g(kLink4) = 1;
  g(kLink3) = -1;
  final_row(g);
  if (d.clearance == Clearance::ankle_and_toe) {
    Eigen::Matrix<double, 1, 5> dtoe = end.J_ankle.row(1);
    dtoe(kLink4) += p.L5 * std::sin(end.q(kLink4));
    final_row(-dtoe);
  }
  if (d.hip_height_bound != HipHeightBound::none) final_row(-end.J_hip.row(1));
  // The hip travel, last.
  out.inequality_jacobian.resize(out.inequality.size() * dim, 0.0);
  row = out.inequality.size() - 1;
  final_row(-end.J_hip.row(0));
}

}  // namespace gaitlab
