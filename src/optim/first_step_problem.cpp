#include "optim/first_step_problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "model/dynamics.hpp"
#include "model/kinematics.hpp"
#include "model/link_trig.hpp"
#include "trajectory/quadrature.hpp"

namespace gaitlab {
namespace {

constexpr double kUpright = std::numbers::pi / 2;

template <typename E>
struct Named {
  E value;
  const char* name;
};

template <typename E, std::size_t N>
E parse_named(const Named<E> (&table)[N], const std::string& name, const char* what) {
  std::string known;
  for (const Named<E>& n : table) {
    if (name == n.name) return n.value;
    known += (known.empty() ? "" : ", ") + std::string(n.name);
  }
  throw std::invalid_argument("unknown " + std::string(what) + " '" + name +
                              "' (choices: " + known + ")");
}

template <typename E, std::size_t N>
std::string name_of(const Named<E> (&table)[N], E value) {
  for (const Named<E>& n : table) {
    if (n.value == value) return n.name;
  }
  return "?";
}

constexpr Named<PerformanceIndex> kIndices[] = {
    {PerformanceIndex::torque_squared_per_distance, "torque_squared_per_distance"},
    {PerformanceIndex::torque_squared, "torque_squared"},
    {PerformanceIndex::absolute_work_per_distance, "absolute_work_per_distance"}};
constexpr Named<Touchdown> kTouchdowns[] = {{Touchdown::ankle_velocity, "ankle_velocity"},
                                            {Touchdown::vertical_velocity, "vertical_velocity"},
                                            {Touchdown::none, "none"}};
constexpr Named<HipCondition> kHips[] = {{HipCondition::horizontal_speed, "horizontal_speed"},
                                         {HipCondition::velocity_vector, "velocity_vector"}};
constexpr Named<Clearance> kClearances[] = {{Clearance::ankle, "ankle"},
                                            {Clearance::ankle_and_toe, "ankle_and_toe"}};

// The integrand of the performance index at one node, with its partial
// derivatives in T and (directly, not through T) in qd.
struct IndexTerms {
  double value;
  Vector5 d_torque;
  Vector5 d_rate;
};

IndexTerms index_terms(PerformanceIndex index, double smoothing, const Vector5& T,
                       const Vector5& qd) {
  if (index != PerformanceIndex::absolute_work_per_distance) {
    return {T.squaredNorm(), 2.0 * T, Vector5::Zero()};
  }
  // sum_m sqrt(P_m^2 + s^2) - s with P_m = T_m w_m: |P| smoothed at the
  // origin so the gradient exists; w = actuator_rates(qd), whose transpose
  // map is generalized_forces().
  const Vector5 w = actuator_rates(qd);
  const Vector5 P = T.cwiseProduct(w);
  const Vector5 r = (P.array().square() + smoothing * smoothing).sqrt();
  const Vector5 slope = P.cwiseQuotient(r);
  return {(r.array() - smoothing).sum(), slope.cwiseProduct(w),
          generalized_forces(slope.cwiseProduct(T))};
}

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
  const ModelParameters& p = model.parameters();
  require(std::abs(p.L1 + p.L2 - (p.L3 + p.L4)) <= 1e-12 * (p.L1 + p.L2),
          "the first step starts with both feet at the origin, which needs model.L1 + model.L2 "
          "= model.L3 + model.L4");
}

FirstStepProblem::FirstStepProblem(FiveLinkModel model, FirstStepDefinition definition)
    : model_(std::move(model)),
      definition_(std::move(definition)),
      basis_(definition_.fourier_terms) {
  validate(definition_, model_);
  const FirstStepDefinition& d = definition_;
  const int K = d.fourier_terms;
  const auto add = [&](const std::string& name, const Range& r) {
    names_.push_back(name);
    lower_.push_back(r.lower);
    upper_.push_back(r.upper);
    return static_cast<int>(names_.size()) - 1;
  };
  // Per free coordinate: thdd(0), th(tf), thd(tf), thdd(tf), a_1..a_K, b_1..b_K.
  // At t = 0 every angle is 90 deg at rest (spec).
  for (Eigen::Index j = 0; j < free_coordinates(); ++j) {
    const std::string n = std::to_string(kLinkNumber[j]);
    std::vector<WeightSource> s(basis_.size());
    s[0] = {-1, kUpright, 0};
    s[1] = {-1, 0.0, 1};
    s[2] = {add("thdd" + n + "(0)", d.bounds.acceleration), 0, 2};
    s[3] = {add("th" + n + "(tf)", d.bounds.terminal_angle), 0, 0};
    s[4] = {add("thd" + n + "(tf)", d.bounds.terminal_rate), 0, 1};
    s[5] = {add("thdd" + n + "(tf)", d.bounds.acceleration), 0, 2};
    for (int k = 0; k < K; ++k)
      s[6 + k] = {add("a" + n + "," + std::to_string(k + 1), d.bounds.fourier), 0, 0};
    for (int k = 0; k < K; ++k)
      s[6 + K + k] = {add("b" + n + "," + std::to_string(k + 1), d.bounds.fourier), 0, 0};
    coordinates_[j] = CoordinateWeights(std::move(s));
  }
  // The HAT is held upright for the whole step (constraint 2).
  std::vector<WeightSource> hat(basis_.size());
  hat[0] = {-1, kUpright, 0};
  hat[3] = {-1, kUpright, 0};
  for (int m : {1, 4}) hat[m].tf_power = 1;
  for (int m : {2, 5}) hat[m].tf_power = 2;
  coordinates_[kLink6] = CoordinateWeights(std::move(hat));
  if (!d.fixed_duration) tf_variable_ = add("tf", d.bounds.duration);

  equality_names_.push_back("Y1(tf)");
  if (d.touchdown == Touchdown::ankle_velocity) equality_names_.push_back("ankle vx(tf)");
  if (d.touchdown != Touchdown::none) equality_names_.push_back("ankle vy(tf)");
  equality_names_.push_back("hip vx(tf) - v");
  if (d.hip == HipCondition::velocity_vector) equality_names_.push_back("hip vy(tf)");

  const int n = nodes(), nb = basis_.size();
  basis_value_.resize(n, nb);
  basis_d1_.resize(n, nb);
  basis_d2_.resize(n, nb);
  Eigen::VectorXd v(nb), d1(nb), d2(nb);
  for (int i = 0; i < n; ++i) {
    basis_.evaluate(static_cast<double>(i) / d.intervals, v, d1, d2);
    basis_value_.row(i) = v;
    basis_d1_.row(i) = d1;
    basis_d2_.row(i) = d2;
  }
  constraint_basis_.resize(constraint_points(), nb);
  for (int c = 0; c < constraint_points(); ++c) {
    basis_.evaluate(static_cast<double>(c + 1) / (d.intervals * d.constraint_refinement), v, d1,
                    d2);
    constraint_basis_.row(c) = v;
  }
  const std::vector<double> w = simpson_weights(d.intervals, 1.0);
  simpson_unit_ = Eigen::Map<const Eigen::VectorXd>(w.data(), n);
}

// Inequalities, in order: at each interior constraint point th1 - th2,
// th4 - th3, -Y1 (and -toe height); at tf th1 - th2, th4 - th3 (and -toe
// height), since the open-interval constraints hold at tf by continuity
// (Y1 >= 0 there is the touchdown equality); last the hip travel.
std::size_t FirstStepProblem::inequality_count() const {
  const bool toe = definition_.clearance == Clearance::ankle_and_toe;
  return (toe ? 4 : 3) * constraint_points() + (toe ? 3 : 2) + 1;
}

std::string FirstStepProblem::inequality_name(std::size_t i, std::span<const double> x) const {
  const bool toe = definition_.clearance == Clearance::ankle_and_toe;
  const std::size_t per_point = toe ? 4 : 3;
  const std::size_t path = per_point * constraint_points();
  static const char* const kinds[] = {"th2 >= th1", "th3 >= th4", "Y1 >= 0", "toe height >= 0"};
  if (i == inequality_count() - 1) return "hip travel X1(tf) >= min-hip-travel";
  if (i >= path) {
    const std::size_t k = i - path;
    return std::string(kinds[k < 2 ? k : 3]) + " at tf";
  }
  const double t = duration(x) * static_cast<double>(i / per_point + 1) /
                   (definition_.intervals * definition_.constraint_refinement);
  char when[32];
  std::snprintf(when, sizeof when, " at t = %.4g s", t);
  return kinds[i % per_point] + std::string(when);
}

double FirstStepProblem::duration(std::span<const double> x) const {
  return tf_variable_ >= 0 ? x[tf_variable_] : *definition_.fixed_duration;
}

PlannedMotion FirstStepProblem::motion(std::span<const double> x) const {
  const double tf = duration(x);
  const int K = definition_.fourier_terms;
  return PlannedMotion({coordinates_[0].trajectory(x, tf, K), coordinates_[1].trajectory(x, tf, K),
                        coordinates_[2].trajectory(x, tf, K), coordinates_[3].trajectory(x, tf, K),
                        coordinates_[4].trajectory(x, tf, K)});
}

std::vector<double> FirstStepProblem::nominal_start() const {
  const double lean = 25.0 * std::numbers::pi / 180.0;
  const ModelParameters& p = model_.parameters();
  // A straight stance leg at 90 - lean deg moves the hip forward at
  // -L thd cos(lean); the swing leg mirrors it with its foot on the ground.
  const double stance_rate = -definition_.speed / ((p.L1 + p.L2) * std::cos(lean));
  std::vector<double> x(dimension(), 0.0);
  for (Eigen::Index j = 0; j < free_coordinates(); ++j) {
    const std::vector<WeightSource>& s = coordinates_[j].sources();
    const bool stance = j == kLink1 || j == kLink2;
    x[s[3].variable] = stance ? kUpright - lean : kUpright + lean;
    x[s[4].variable] = stance ? stance_rate : 0.0;
  }
  if (tf_variable_ >= 0) x[tf_variable_] = 0.6;
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lower_[i], upper_[i]);
  return x;
}

void FirstStepProblem::evaluate(std::span<const double> x, bool gradients,
                                NlpEvaluation& out) const {
  const FirstStepDefinition& d = definition_;
  const int n = nodes(), nb = basis_.size(), dim = static_cast<int>(dimension());
  const double tf = duration(x);

  const DurationPowers tf_powers(tf);
  Eigen::Matrix<double, Eigen::Dynamic, 5> W(nb, 5);
  for (Eigen::Index j = 0; j < 5; ++j) W.col(j) = coordinates_[j].weights(x, tf_powers);
  // Node kinematics: q = B W, qd = B' W / tf, qdd = B'' W / tf^2 (tau = t/tf).
  // Coefficient-wise products: at these sizes Eigen's blocked GEMM spends
  // more on packing than on arithmetic.
  const Eigen::Matrix<double, Eigen::Dynamic, 5> Q = basis_value_.lazyProduct(W);
  const Eigen::Matrix<double, Eigen::Dynamic, 5> QD = basis_d1_.lazyProduct(W) / tf;
  const Eigen::Matrix<double, Eigen::Dynamic, 5> QDD = basis_d2_.lazyProduct(W) / (tf * tf);

  // Performance index: I = sum_i s_i phi_i, s_i = tf * Simpson's unit weight.
  // Each node's sines and cosines are kept for the path constraints there.
  // (Workspace is local: evaluate() runs concurrently from multi-start threads.)
  std::vector<LinkTrig> node_trig(n);
  double integral = 0;
  Eigen::Matrix<double, Eigen::Dynamic, 5> GQ, GQD, GQDD;  // s_i dphi_i/d(q, qd, qdd)
  double d_integral_d_tf = 0;                              // through qd and qdd at fixed weights
  if (gradients) {
    GQ.resize(n, 5);
    GQD.resize(n, 5);
    GQDD.resize(n, 5);
  }
  for (int i = 0; i < n; ++i) {
    const Vector5 qd = QD.row(i).transpose(), qdd = QDD.row(i).transpose();
    const LinkTrig& trig = node_trig[i] = link_trig(Q.row(i).transpose());
    const double s = tf * simpson_unit_(i);
    if (!gradients) {
      const Vector5 T = inverse_dynamics(model_, trig, qd, qdd);
      integral += s * index_terms(d.index, d.power_smoothing, T, qd).value;
      continue;
    }
    const InverseDynamicsDerivatives D = inverse_dynamics_derivatives(model_, trig, qd, qdd);
    const Vector5 T = torque_map() * D.generalized;
    const IndexTerms phi = index_terms(d.index, d.power_smoothing, T, qd);
    integral += s * phi.value;
    // dphi/dQ = dphi/dT . dT/dQ (row vector), then through the dynamics.
    const Eigen::Matrix<double, 1, 5> by_Q = phi.d_torque.transpose() * torque_map();
    const Eigen::Matrix<double, 1, 5> gq = by_Q * D.d_angles;
    const Eigen::Matrix<double, 1, 5> gqd = by_Q * D.d_rates + phi.d_rate.transpose();
    const Eigen::Matrix<double, 1, 5> gqdd = by_Q * D.d_accelerations;
    GQ.row(i) = s * gq;
    GQD.row(i) = s * gqd;
    GQDD.row(i) = s * gqdd;
    d_integral_d_tf += s * (-gqd.dot(qd) - 2.0 * gqdd.dot(qdd)) / tf;
  }

  // Terminal state: exactly the boundary weights (the Fourier part vanishes there).
  Vector5 qf, qdf;
  for (Eigen::Index j = 0; j < 5; ++j) {
    qf(j) = coordinates_[j].value(3, x);
    qdf(j) = coordinates_[j].value(4, x);
  }
  const ChainPoint hip = hip_point(model_), ankle = swing_ankle_point(model_);
  const Vector5 q0 = Vector5::Constant(kUpright);
  const double travel = position(hip, qf).x() - position(hip, q0).x();
  const bool normalized = d.index != PerformanceIndex::torque_squared;
  // Below the minimum travel the constraint below is violated; holding d
  // there keeps J finite and positive on the infeasible side.
  const double distance = std::max(travel, d.min_hip_travel);
  out.cost = normalized ? integral / distance : integral;

  const Eigen::Matrix<double, 2, 5> J_hip = jacobian(hip, qf), J_ankle = jacobian(ankle, qf);
  const Vector2 v_hip = J_hip * qdf, v_ankle = J_ankle * qdf;
  out.equality.clear();
  out.equality.push_back(position(ankle, qf).y());
  if (d.touchdown == Touchdown::ankle_velocity) out.equality.push_back(v_ankle.x());
  if (d.touchdown != Touchdown::none) out.equality.push_back(v_ankle.y());
  out.equality.push_back(v_hip.x() - d.speed);
  if (d.hip == HipCondition::velocity_vector) out.equality.push_back(v_hip.y());

  // Path constraints (g <= 0) at the interior constraint points: th1 - th2,
  // th4 - th3, -Y1 and, with toe clearance, -toe height.
  const bool toe = d.clearance == Clearance::ankle_and_toe;
  const ModelParameters& p = model_.parameters();
  std::vector<LinkTrig> constraint_trig(constraint_points());
  out.inequality.clear();
  for (int c = 0; c < constraint_points(); ++c) {
    // Every r-th constraint point is a quadrature node: reuse its trig.
    const int r = d.constraint_refinement;
    const bool at_node = (c + 1) % r == 0;
    const Vector5 q = at_node ? Vector5(Q.row((c + 1) / r).transpose())
                              : Vector5((constraint_basis_.row(c) * W).transpose());
    const LinkTrig& trig = constraint_trig[c] = at_node ? node_trig[(c + 1) / r] : link_trig(q);
    out.inequality.push_back(q(kLink1) - q(kLink2));
    out.inequality.push_back(q(kLink4) - q(kLink3));
    const double Y1 = position(ankle, trig).y();
    out.inequality.push_back(-Y1);
    if (toe) out.inequality.push_back(-(Y1 - p.L5 * trig.cos_q(kLink4)));
  }
  out.inequality.push_back(qf(kLink1) - qf(kLink2));
  out.inequality.push_back(qf(kLink4) - qf(kLink3));
  if (toe) out.inequality.push_back(-(position(ankle, qf).y() - p.L5 * std::cos(qf(kLink4))));
  out.inequality.push_back(d.min_hip_travel - travel);
  if (!gradients) return;

  // --- Gradients -----------------------------------------------------------
  const auto variable = [&](Eigen::Index j, int m) {
    return coordinates_[j].sources()[m].variable;
  };

  // Cost: dI/dW per coordinate, then through the weights to x.
  out.cost_gradient.assign(dim, 0.0);
  const Eigen::Matrix<double, Eigen::Dynamic, 5> dI_dW = basis_value_.transpose() * GQ +
                                                         basis_d1_.transpose() * GQD / tf +
                                                         basis_d2_.transpose() * GQDD / (tf * tf);
  for (Eigen::Index j = 0; j < free_coordinates(); ++j) {
    coordinates_[j].add_gradient(dI_dW.col(j), 1.0, x, tf_powers, tf_variable_,
                                 out.cost_gradient.data());
  }
  // Simpson's weights scale with tf.
  if (tf_variable_ >= 0) out.cost_gradient[tf_variable_] += d_integral_d_tf + integral / tf;
  if (normalized) {
    for (double& g : out.cost_gradient) g /= distance;
    if (travel > d.min_hip_travel) {
      for (Eigen::Index j = 0; j < free_coordinates(); ++j) {
        out.cost_gradient[variable(j, 3)] -= out.cost * J_hip(0, j) / distance;
      }
    }
  }

  // Terminal equalities depend on th(tf) (weight 3) and thd(tf) (weight 4) only.
  out.equality_jacobian.assign(equality_count() * dim, 0.0);
  const Eigen::Matrix<double, 2, 5> dv_hip = velocity_angle_derivative(hip, qf, qdf);
  const Eigen::Matrix<double, 2, 5> dv_ankle = velocity_angle_derivative(ankle, qf, qdf);
  std::size_t row = 0;
  const auto terminal_row = [&](const Eigen::Matrix<double, 1, 5>& d_angle,
                                const Eigen::Matrix<double, 1, 5>& d_rate) {
    double* r = &out.equality_jacobian[row++ * dim];
    for (Eigen::Index j = 0; j < free_coordinates(); ++j) {
      r[variable(j, 3)] += d_angle(j);
      r[variable(j, 4)] += d_rate(j);
    }
  };
  const Eigen::Matrix<double, 1, 5> zero = Eigen::Matrix<double, 1, 5>::Zero();
  terminal_row(J_ankle.row(1), zero);
  if (d.touchdown == Touchdown::ankle_velocity) terminal_row(dv_ankle.row(0), J_ankle.row(0));
  if (d.touchdown != Touchdown::none) terminal_row(dv_ankle.row(1), J_ankle.row(1));
  terminal_row(dv_hip.row(0), J_hip.row(0));
  if (d.hip == HipCondition::velocity_vector) terminal_row(dv_hip.row(1), J_hip.row(1));

  // Path constraints: g(q_i) with q_ij = B_i . w_j.
  out.inequality_jacobian.assign(inequality_count() * dim, 0.0);
  row = 0;
  const auto node_row = [&](int i, const Eigen::Matrix<double, 1, 5>& dg_dq) {
    double* r = &out.inequality_jacobian[row++ * dim];
    for (Eigen::Index j = 0; j < free_coordinates(); ++j) {
      if (dg_dq(j) == 0) continue;
      coordinates_[j].add_gradient(constraint_basis_.row(i), dg_dq(j), x, tf_powers, tf_variable_,
                                   r);
    }
  };
  for (int i = 0; i < constraint_points(); ++i) {
    const LinkTrig& trig = constraint_trig[i];
    Eigen::Matrix<double, 1, 5> g = zero;
    g(kLink1) = 1;
    g(kLink2) = -1;
    node_row(i, g);
    g = zero;
    g(kLink4) = 1;
    g(kLink3) = -1;
    node_row(i, g);
    const Eigen::Matrix<double, 1, 5> dY1 = jacobian(ankle, trig).row(1);
    node_row(i, -dY1);
    if (toe) {
      Eigen::Matrix<double, 1, 5> dtoe = dY1;
      dtoe(kLink4) += p.L5 * trig.sin_q(kLink4);
      node_row(i, -dtoe);
    }
  }
  // At tf: functions of the terminal angles (weight 3) alone.
  const auto final_row = [&](const Eigen::Matrix<double, 1, 5>& dg_dqf) {
    double* r = &out.inequality_jacobian[row++ * dim];
    for (Eigen::Index j = 0; j < free_coordinates(); ++j) r[variable(j, 3)] += dg_dqf(j);
  };
  Eigen::Matrix<double, 1, 5> g = zero;
  g(kLink1) = 1;
  g(kLink2) = -1;
  final_row(g);
  g = zero;
  g(kLink4) = 1;
  g(kLink3) = -1;
  final_row(g);
  if (toe) {
    Eigen::Matrix<double, 1, 5> dtoe = J_ankle.row(1);
    dtoe(kLink4) += p.L5 * std::sin(qf(kLink4));
    final_row(-dtoe);
  }
  final_row(-J_hip.row(0));
}

}  // namespace gaitlab
