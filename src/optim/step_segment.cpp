#include "optim/step_segment.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "model/dynamics.hpp"
#include "model/ground_reaction.hpp"
#include "model/kinematics.hpp"
#include "model/link_trig.hpp"
#include "trajectory/quadrature.hpp"

namespace gaitlab {
namespace {

// The integrand of the performance index at one node, with its partial
// derivatives in T and (directly, not through T) in qd.
struct IndexTerms {
  double value;
  Vector5 d_torque;
  Vector5 d_rate;
};

// sum_m sqrt(P_m^2 + s^2) - s with P_m = T_m w_m: |P| smoothed at the
// origin so the gradient exists; w = actuator_rates(qd), whose transpose map
// is generalized_forces(). Returns the roots r_m.
Vector5 smoothed_power(double smoothing, const Vector5& P) {
  return (P.array().square() + smoothing * smoothing).sqrt();
}

// phi alone, by the same expressions as index_terms(): an evaluation without
// gradients skips the partials (returning them cost 4 % of it).
double index_value(bool absolute_work, double smoothing, const Vector5& T, const Vector5& qd) {
  if (!absolute_work) return T.squaredNorm();
  const Vector5 r = smoothed_power(smoothing, T.cwiseProduct(actuator_rates(qd)));
  return (r.array() - smoothing).sum();
}

IndexTerms index_terms(bool absolute_work, double smoothing, const Vector5& T, const Vector5& qd) {
  if (!absolute_work) return {T.squaredNorm(), 2.0 * T, Vector5::Zero()};
  const Vector5 w = actuator_rates(qd);
  const Vector5 P = T.cwiseProduct(w);
  const Vector5 r = smoothed_power(smoothing, P);
  const Vector5 slope = P.cwiseQuotient(r);
  return {(r.array() - smoothing).sum(), slope.cwiseProduct(w),
          generalized_forces(slope.cwiseProduct(T))};
}

}  // namespace

StepSegment::StepSegment(const FiveLinkModel& model, const SegmentSettings& settings,
                         std::array<CoordinateWeights, 5> coordinates, int duration_variable,
                         double duration)
    : model_(model),
      settings_(settings),
      coordinates_(std::move(coordinates)),
      duration_variable_(duration_variable),
      fixed_duration_(duration),
      basis_(settings.fourier_terms) {
  // CoordinateWeights::add_gradient sums the tf entry apart from the weights'.
  for (const CoordinateWeights& c : coordinates_) {
    if (duration_variable >= 0 && c.uses_variable(duration_variable)) {
      throw std::logic_error("step segment: a joint weight is the duration variable itself");
    }
  }
  const int n = settings_.intervals + 1, nb = basis_.size();
  basis_value_.resize(n, nb);
  basis_d1_.resize(n, nb);
  basis_d2_.resize(n, nb);
  Eigen::VectorXd v(nb), d1(nb), d2(nb);
  for (int i = 0; i < n; ++i) {
    basis_.evaluate(static_cast<double>(i) / settings_.intervals, v, d1, d2);
    basis_value_.row(i) = v;
    basis_d1_.row(i) = d1;
    basis_d2_.row(i) = d2;
  }
  constraint_basis_.resize(constraint_points(), nb);
  constraint_basis_d1_.resize(constraint_points(), nb);
  constraint_basis_d2_.resize(constraint_points(), nb);
  for (int c = 0; c < constraint_points(); ++c) {
    basis_.evaluate(
        static_cast<double>(c + 1) / (settings_.intervals * settings_.constraint_refinement), v, d1,
        d2);
    constraint_basis_.row(c) = v;
    constraint_basis_d1_.row(c) = d1;
    constraint_basis_d2_.row(c) = d2;
  }
  const std::vector<double> w = simpson_weights(settings_.intervals, 1.0);
  simpson_unit_ = Eigen::Map<const Eigen::VectorXd>(w.data(), n);
}

int StepSegment::constraints_per_point() const {
  const SegmentSettings& s = settings_;
  return 3 + (s.toe_clearance ? 1 : 0) + (s.min_hip_height ? 1 : 0) + (s.max_foot_height ? 2 : 0) +
         (s.max_thigh_angle ? 1 : 0) + (s.min_thigh_angle ? 1 : 0);
}

std::string StepSegment::inequality_name(std::size_t i, double duration) const {
  const SegmentSettings& s = settings_;
  const double points = s.intervals * s.constraint_refinement;
  char when[32];
  const std::size_t per_point = static_cast<std::size_t>(constraints_per_point());
  const std::size_t point_rows = per_point * static_cast<std::size_t>(constraint_points());
  const std::size_t torque_row_count = static_cast<std::size_t>(torque_rows());
  if (i >= point_rows + torque_row_count) {
    static constexpr const char* kContactNames[kContactRows] = {
        "Fy >= minimum", "CoP within the sole", "|Fx| <= mu Fy"};
    const std::size_t k = i - point_rows - torque_row_count;
    std::snprintf(when, sizeof when, " at t = %.4g s",
                  duration * static_cast<double>(k / kContactRows) / points);
    return kContactNames[k % kContactRows] + std::string(when);
  }
  if (i >= point_rows) {
    const std::size_t k = i - point_rows;
    std::snprintf(when, sizeof when, " at t = %.4g s",
                  duration * static_cast<double>(k / 5) / points);
    return "|T" + std::to_string(kLinkNumber[static_cast<Eigen::Index>(k % 5)]) + "| <= limit" +
           when;
  }
  std::vector<const char*> kinds{"th2 >= th1", "th3 >= th4", "Y1 >= 0"};
  if (s.toe_clearance) kinds.push_back("toe height >= 0");
  if (s.min_hip_height) kinds.push_back("hip height >= minimum");
  if (s.max_foot_height) {
    kinds.push_back("swing ankle height <= maximum");
    kinds.push_back("swing toe height <= maximum");
  }
  if (s.max_thigh_angle) kinds.push_back("th3 <= maximum");
  if (s.min_thigh_angle) kinds.push_back("th3 >= minimum");
  std::snprintf(when, sizeof when, " at t = %.4g s",
                duration * static_cast<double>(i / per_point + 1) / points);
  return kinds[i % per_point] + std::string(when);
}

Vector5 StepSegment::start_angles(std::span<const double> x) const {
  Vector5 q;
  for (Eigen::Index j = 0; j < 5; ++j) q(j) = coordinates_[j].value(0, x);
  return q;
}

Vector5 StepSegment::end_angles(std::span<const double> x) const {
  Vector5 q;
  for (Eigen::Index j = 0; j < 5; ++j) q(j) = coordinates_[j].value(3, x);
  return q;
}

Vector5 StepSegment::end_rates(std::span<const double> x) const {
  Vector5 qd;
  for (Eigen::Index j = 0; j < 5; ++j) qd(j) = coordinates_[j].value(4, x);
  return qd;
}

PlannedMotion StepSegment::motion(std::span<const double> x) const {
  const double T = duration(x);
  const int K = settings_.fourier_terms;
  return PlannedMotion({coordinates_[0].trajectory(x, T, K), coordinates_[1].trajectory(x, T, K),
                        coordinates_[2].trajectory(x, T, K), coordinates_[3].trajectory(x, T, K),
                        coordinates_[4].trajectory(x, T, K)});
}

// Crocoddyl's "data" beside the segment's "model": the node kinematics, the
// sines and cosines kept for the path constraints, and (with gradients) the
// integrands' partials at the nodes. Local to each call: evaluate() runs
// concurrently from multi-start threads.
struct StepSegment::Workspace {
  explicit Workspace(double duration) : tf(duration), tf_powers(duration) {}
  double tf;
  DurationPowers tf_powers;
  NodeMatrix W;           // basis weights, a column per coordinate
  NodeMatrix Q, QD, QDD;  // q, qd, qdd at the nodes
  std::vector<LinkTrig> node_trig, constraint_trig;
  // s_i d(phi_i)/d(q, qd, qdd) and s_i d(e_i^2)/d(q, qd) at node i, and the
  // integrals' tf-derivatives through qd and qdd at fixed weights.
  NodeMatrix GQ, GQD, GQDD, SQ, SQD;
  double d_energy_d_tf = 0, d_speed_d_tf = 0;
  // With torque limits or contact: T at the nodes (and with gradients its
  // derivatives), from the cost's own inverse dynamics, for the load rows
  // at the nodes.
  std::vector<Vector5> node_torque;
  std::vector<InverseDynamicsDerivatives> node_derivatives;
};

void StepSegment::evaluate(std::span<const double> x, bool gradients, int dim,
                           Integrals& out_integrals, NlpEvaluation& out) const {
  const bool tracking = settings_.tracked_speed.has_value();
  Workspace ws = node_kinematics(x);
  const std::size_t first_row = out.inequality.size();
  out_integrals.energy = index_integral(ws, gradients);
  out_integrals.speed_error = tracking ? speed_error_integral(ws, gradients) : 0.0;
  append_path_constraints(ws, out.inequality);
  append_torque_constraints(ws, out.inequality);
  append_contact_constraints(ws, out.inequality);
  if (!gradients) return;

  integral_gradient(ws, x, dim, ws.GQ, ws.GQD, &ws.GQDD, ws.d_energy_d_tf, out_integrals.energy,
                    out_integrals.d_energy);
  if (tracking) {
    integral_gradient(ws, x, dim, ws.SQ, ws.SQD, nullptr, ws.d_speed_d_tf,
                      out_integrals.speed_error, out_integrals.d_speed_error);
  }
  out.inequality_jacobian.resize(out.inequality.size() * dim, 0.0);
  append_path_constraint_jacobian(ws, x, dim, first_row, out);
  const std::size_t torque_row =
      first_row + static_cast<std::size_t>(constraints_per_point() * constraint_points());
  append_torque_constraint_jacobian(ws, x, dim, torque_row, out);
  append_contact_constraint_jacobian(ws, x, dim,
                                     torque_row + static_cast<std::size_t>(torque_rows()), out);
}

// The joint angles of paper eqs. 2-4 at the nodes, in QuinticFourierBasis
// form: q = B W, qd = B' W / tf, qdd = B'' W / tf^2 (tau = t / tf).
StepSegment::Workspace StepSegment::node_kinematics(std::span<const double> x) const {
  const int nb = basis_.size();
  Workspace ws(duration(x));
  const double tf = ws.tf;
  ws.W.resize(nb, 5);
  for (Eigen::Index j = 0; j < 5; ++j) ws.W.col(j) = coordinates_[j].weights(x, ws.tf_powers);
  // Coefficient-wise products: at these sizes Eigen's blocked GEMM spends
  // more on packing than on arithmetic.
  ws.Q = basis_value_.lazyProduct(ws.W);
  ws.QD = basis_d1_.lazyProduct(ws.W) / tf;
  ws.QDD = basis_d2_.lazyProduct(ws.W) / (tf * tf);
  link_trig_rows(ws.Q, ws.node_trig);
  return ws;
}

// The performance index's integral int_0^tf phi dt (paper eq. 1; phi = sum
// T^2 or the smoothed sum |T w|) by composite Simpson's rule (spec, "The
// paper's first step": Cost): sum_i s_i phi_i, s_i = tf * Simpson's unit
// weight, T from the inverse dynamics at each node. With gradients the
// dynamics' derivative routine gives T and its partials at once, and the
// node partials go to ws.GQ, ws.GQD, ws.GQDD and ws.d_energy_d_tf.
double StepSegment::index_integral(Workspace& ws, bool gradients) const {
  const SegmentSettings& s = settings_;
  const int n = s.intervals + 1;
  const double tf = ws.tf;
  if (gradients) {
    ws.GQ.resize(n, 5);
    ws.GQD.resize(n, 5);
    ws.GQDD.resize(n, 5);
  }
  const bool keep = s.torque_limit.has_value() || s.contact.has_value();
  if (keep) {
    ws.node_torque.resize(static_cast<std::size_t>(n));
    if (gradients) ws.node_derivatives.resize(static_cast<std::size_t>(n));
  }
  double energy = 0;
  for (int i = 0; i < n; ++i) {
    const Vector5 qd = ws.QD.row(i).transpose(), qdd = ws.QDD.row(i).transpose();
    const LinkTrig& trig = ws.node_trig[i];
    const double w = tf * simpson_unit_(i);
    const auto at = static_cast<std::size_t>(i);
    if (!gradients) {
      const Vector5 T = inverse_dynamics(model_, trig, qd, qdd);
      if (keep) ws.node_torque[at] = T;
      energy += w * index_value(s.absolute_work, s.power_smoothing, T, qd);
      continue;
    }
    const InverseDynamicsDerivatives D = inverse_dynamics_derivatives(model_, trig, qd, qdd);
    const Vector5 T = torque_map() * D.generalized;
    if (keep) {
      ws.node_torque[at] = T;
      ws.node_derivatives[at] = D;
    }
    const IndexTerms phi = index_terms(s.absolute_work, s.power_smoothing, T, qd);
    energy += w * phi.value;
    // dphi/dQ = dphi/dT . dT/dQ (row vector), then through the dynamics.
    const Eigen::Matrix<double, 1, 5> by_Q = phi.d_torque.transpose() * torque_map();
    const Eigen::Matrix<double, 1, 5> gq = by_Q * D.d_angles;
    const Eigen::Matrix<double, 1, 5> gqd = by_Q * D.d_rates + phi.d_rate.transpose();
    const Eigen::Matrix<double, 1, 5> gqdd = by_Q * D.d_accelerations;
    ws.GQ.row(i) = w * gq;
    ws.GQD.row(i) = w * gqd;
    ws.GQDD.row(i) = w * gqdd;
    ws.d_energy_d_tf += w * (-gqd.dot(qd) - 2.0 * gqdd.dot(qdd)) / tf;
  }
  return energy;
}

// Constraint 1 (paper: dX1/dt = v) read as least squares inside the step:
// int_0^tf (dX1/dt - v)^2 dt on the same Simpson weights, with dX1/dt =
// -L1 sin(th1) thd1 - L2 sin(th2) thd2 (spec, "Generalized coordinates": H =
// A1 + L1 u(th1) + L2 u(th2)). With gradients the node partials go to ws.SQ,
// ws.SQD and ws.d_speed_d_tf.
double StepSegment::speed_error_integral(Workspace& ws, bool gradients) const {
  const int n = settings_.intervals + 1;
  const double tf = ws.tf, v = *settings_.tracked_speed;
  const ModelParameters& p = model_.parameters();
  if (gradients) {
    ws.SQ.setZero(n, 5);
    ws.SQD.setZero(n, 5);
  }
  double speed_error = 0;
  for (int i = 0; i < n; ++i) {
    const Vector5 qd = ws.QD.row(i).transpose();
    const LinkTrig& trig = ws.node_trig[i];
    const double w = tf * simpson_unit_(i);
    const double e =
        -p.L1 * trig.sin_q(kLink1) * qd(kLink1) - p.L2 * trig.sin_q(kLink2) * qd(kLink2) - v;
    speed_error += w * e * e;
    if (!gradients) continue;
    ws.SQ(i, kLink1) = w * 2 * e * (-p.L1 * trig.cos_q(kLink1) * qd(kLink1));
    ws.SQ(i, kLink2) = w * 2 * e * (-p.L2 * trig.cos_q(kLink2) * qd(kLink2));
    ws.SQD(i, kLink1) = w * 2 * e * (-p.L1 * trig.sin_q(kLink1));
    ws.SQD(i, kLink2) = w * 2 * e * (-p.L2 * trig.sin_q(kLink2));
    ws.d_speed_d_tf += -ws.SQD.row(i).dot(qd.transpose()) / tf;
  }
  return speed_error;
}

// The path constraints g <= 0 at the interior constraint points (spec, "The
// paper's first step": th2 >= th1 and th3 >= th4, constraint 3; Y1 >= 0,
// constraint 4), and when enabled the toe T2 = A2 + L5 (sin th4, -cos th4)
// (spec, "Generalized coordinates") above the ground and the hip above its
// minimum. Each point's sines and cosines are kept for the Jacobian.
void StepSegment::append_path_constraints(Workspace& ws, std::vector<double>& g) const {
  const SegmentSettings& s = settings_;
  const ModelParameters& p = model_.parameters();
  const ChainPoint ankle = swing_ankle_point(model_), hip = hip_point(model_);
  const int r = s.constraint_refinement;
  ws.constraint_trig.resize(constraint_points());
  for (int c = 0; c < constraint_points(); ++c) {
    // Every r-th constraint point is a quadrature node: reuse its trig.
    const bool at_node = (c + 1) % r == 0;
    const Vector5 q = at_node ? Vector5(ws.Q.row((c + 1) / r).transpose())
                              : Vector5((constraint_basis_.row(c) * ws.W).transpose());
    const LinkTrig& trig = ws.constraint_trig[c] =
        at_node ? ws.node_trig[(c + 1) / r] : link_trig(q);
    g.push_back(q(kLink1) - q(kLink2));
    g.push_back(q(kLink4) - q(kLink3));
    const double Y1 = position(ankle, trig).y();
    g.push_back(-Y1);
    const double toe = Y1 - p.L5 * trig.cos_q(kLink4);
    if (s.toe_clearance) g.push_back(-toe);
    if (s.min_hip_height) g.push_back(*s.min_hip_height - position(hip, trig).y());
    if (s.max_foot_height) {
      g.push_back(Y1 - *s.max_foot_height);
      g.push_back(toe - *s.max_foot_height);
    }
    if (s.max_thigh_angle) g.push_back(q(kLink3) - *s.max_thigh_angle);
    if (s.min_thigh_angle) g.push_back(*s.min_thigh_angle - q(kLink3));
  }
}

StepSegment::PointKinematics StepSegment::load_point(const Workspace& ws, int p) const {
  const int r = settings_.constraint_refinement;
  PointKinematics k;
  if (p % r == 0) {  // a quadrature node
    const int i = p / r;
    k.q = ws.Q.row(i).transpose();
    k.qd = ws.QD.row(i).transpose();
    k.qdd = ws.QDD.row(i).transpose();
    k.trig = &ws.node_trig[static_cast<std::size_t>(i)];
    k.value = &basis_value_;
    k.d1 = &basis_d1_;
    k.d2 = &basis_d2_;
    k.row = i;
    k.node = i;
    return k;
  }
  const int c = p - 1;
  k.value = &constraint_basis_;
  k.d1 = &constraint_basis_d1_;
  k.d2 = &constraint_basis_d2_;
  k.row = c;
  k.q = (constraint_basis_.row(c) * ws.W).transpose();
  k.qd = (constraint_basis_d1_.row(c) * ws.W).transpose() / ws.tf;
  k.qdd = (constraint_basis_d2_.row(c) * ws.W).transpose() / (ws.tf * ws.tf);
  k.trig = &ws.constraint_trig[static_cast<std::size_t>(c)];
  return k;
}

// |T_j| <= limit_j as (T_j / limit_j)^2 - 1 <= 0: one smooth row per joint
// rather than two, and dimensionless like a relative tolerance.
void StepSegment::append_torque_constraints(const Workspace& ws, std::vector<double>& g) const {
  if (!settings_.torque_limit) return;
  const Vector5& limit = *settings_.torque_limit;
  for (int p = 0; p < load_points(); ++p) {
    const PointKinematics k = load_point(ws, p);
    const Vector5 T = k.node >= 0 ? ws.node_torque[static_cast<std::size_t>(k.node)]
                                  : inverse_dynamics(model_, *k.trig, k.qd, k.qdd);
    for (Eigen::Index j = 0; j < 5; ++j) g.push_back(std::pow(T(j) / limit(j), 2) - 1);
  }
}

// The contact rows of the stance foot (model/ground_reaction.hpp): its
// load (Fx, Fy, T1) at each load point, T1 from the same inverse dynamics
// as the torque rows.
void StepSegment::append_contact_constraints(const Workspace& ws, std::vector<double>& g) const {
  if (!settings_.contact) return;
  for (int p = 0; p < load_points(); ++p) {
    const PointKinematics k = load_point(ws, p);
    const Vector5 T = k.node >= 0 ? ws.node_torque[static_cast<std::size_t>(k.node)]
                                  : inverse_dynamics(model_, *k.trig, k.qd, k.qdd);
    const FootLoad load = stance_foot_load(model_, *k.trig, k.qd, k.qdd, T(kLink1));
    for (double row : contact_constraints(*settings_.contact, load)) g.push_back(row);
  }
}

// An integral's gradient in x from its node partials (gq, gqd, gqdd: s_i
// times the integrand's derivatives): through q = B W, qd = B' W / tf and
// qdd = B'' W / tf^2 to each free coordinate's weights, then to x. The
// duration enters through qd and qdd (explicit_tf) and through Simpson's
// weights, which scale with it (value / tf).
void StepSegment::integral_gradient(const Workspace& ws, std::span<const double> x, int dim,
                                    const NodeMatrix& gq, const NodeMatrix& gqd,
                                    const NodeMatrix* gqdd, double explicit_tf, double value,
                                    std::vector<double>& grad) const {
  const double tf = ws.tf;
  grad.assign(dim, 0.0);
  NodeMatrix dW = basis_value_.transpose() * gq + basis_d1_.transpose() * gqd / tf;
  if (gqdd) dW += basis_d2_.transpose() * (*gqdd) / (tf * tf);
  for (Eigen::Index j = 0; j < kFreeCoordinates; ++j) {
    coordinates_[j].add_gradient(dW.col(j), 1.0, x, ws.tf_powers, duration_variable_, grad.data());
  }
  if (duration_variable_ >= 0) grad[duration_variable_] += explicit_tf + value / tf;
}

// The path constraints' rows, appended below those already in
// out.inequality_jacobian: g(q_c) with q_cj = B_c . w_j, so dg/dw_j =
// dg/dq_j B_c, then through the weights to x.
void StepSegment::append_path_constraint_jacobian(const Workspace& ws, std::span<const double> x,
                                                  int dim, std::size_t row,
                                                  NlpEvaluation& out) const {
  const SegmentSettings& s = settings_;
  const ModelParameters& p = model_.parameters();
  const ChainPoint ankle = swing_ankle_point(model_), hip = hip_point(model_);
  const Eigen::Matrix<double, 1, 5> zero = Eigen::Matrix<double, 1, 5>::Zero();
  const auto point_row = [&](int c, const Eigen::Matrix<double, 1, 5>& dg_dq) {
    double* g = &out.inequality_jacobian[row++ * dim];
    for (Eigen::Index j = 0; j < kFreeCoordinates; ++j) {
      if (dg_dq(j) == 0) continue;
      coordinates_[j].add_gradient(constraint_basis_.row(c), dg_dq(j), x, ws.tf_powers,
                                   duration_variable_, g);
    }
  };
  for (int c = 0; c < constraint_points(); ++c) {
    const LinkTrig& trig = ws.constraint_trig[c];
    Eigen::Matrix<double, 1, 5> g = zero;
    g(kLink1) = 1;
    g(kLink2) = -1;
    point_row(c, g);
    g = zero;
    g(kLink4) = 1;
    g(kLink3) = -1;
    point_row(c, g);
    const Eigen::Matrix<double, 1, 5> dY1 = jacobian(ankle, trig).row(1);
    point_row(c, -dY1);
    Eigen::Matrix<double, 1, 5> dtoe = dY1;
    dtoe(kLink4) += p.L5 * trig.sin_q(kLink4);
    if (s.toe_clearance) point_row(c, -dtoe);
    if (s.min_hip_height) point_row(c, -jacobian(hip, trig).row(1));
    if (s.max_foot_height) {
      point_row(c, dY1);
      point_row(c, dtoe);
    }
    if (s.max_thigh_angle) point_row(c, Eigen::Matrix<double, 1, 5>::Unit(kLink3));
    if (s.min_thigh_angle) point_row(c, -Eigen::Matrix<double, 1, 5>::Unit(kLink3));
  }
}

// The torque rows: T = P Q(q, qd, qdd) (P = torque_map()) at point p, with
// the partials of T_j through add_load_row_gradient.
void StepSegment::append_torque_constraint_jacobian(const Workspace& ws, std::span<const double> x,
                                                    int dim, std::size_t row,
                                                    NlpEvaluation& out) const {
  if (!settings_.torque_limit) return;
  const Vector5& limit = *settings_.torque_limit;
  for (int p = 0; p < load_points(); ++p) {
    const PointKinematics k = load_point(ws, p);
    const InverseDynamicsDerivatives D =
        k.node >= 0 ? ws.node_derivatives[static_cast<std::size_t>(k.node)]
                    : inverse_dynamics_derivatives(model_, *k.trig, k.qd, k.qdd);
    const Vector5 T = torque_map() * D.generalized;
    const Matrix5 dq = torque_map() * D.d_angles, dqd = torque_map() * D.d_rates,
                  dqdd = torque_map() * D.d_accelerations;
    for (Eigen::Index j = 0; j < 5; ++j) {
      double* g = &out.inequality_jacobian[row++ * dim];
      const double dg_dT = 2 * T(j) / (limit(j) * limit(j));
      add_load_row_gradient(ws, x, k, dq.row(j), dqd.row(j), dqdd.row(j), dg_dT, g);
    }
  }
}

// The contact rows: g(Fx, Fy, T1), so dg/d(q, qd, qdd) = dg/d(Fx, Fy, T1)
// d(Fx, Fy, T1)/d(q, qd, qdd), the force's partials from
// ground_force_derivatives and T1's from the inverse dynamics.
void StepSegment::append_contact_constraint_jacobian(const Workspace& ws, std::span<const double> x,
                                                     int dim, std::size_t row,
                                                     NlpEvaluation& out) const {
  if (!settings_.contact) return;
  for (int p = 0; p < load_points(); ++p) {
    const PointKinematics k = load_point(ws, p);
    std::optional<InverseDynamicsDerivatives> between;
    if (k.node < 0) between = inverse_dynamics_derivatives(model_, *k.trig, k.qd, k.qdd);
    const InverseDynamicsDerivatives& D =
        k.node >= 0 ? ws.node_derivatives[static_cast<std::size_t>(k.node)] : *between;
    const GroundForceDerivatives F = ground_force_derivatives(model_, *k.trig, k.qd, k.qdd);
    const auto ankle = torque_map().row(kLink1);
    const FootLoad load{F.force, ankle.dot(D.generalized)};
    const Eigen::Matrix<double, kContactRows, 3> C =
        contact_constraint_jacobian(*settings_.contact, load);
    // The load's partials, rows Fx, Fy, T1.
    Eigen::Matrix<double, 3, 5> dq, dqd, dqdd;
    dq << F.d_angles, ankle * D.d_angles;
    dqd << F.d_rates, ankle * D.d_rates;
    dqdd << F.d_accelerations, ankle * D.d_accelerations;
    const Eigen::Matrix<double, kContactRows, 5> gq = C * dq, gqd = C * dqd, gqdd = C * dqdd;
    for (int r = 0; r < kContactRows; ++r) {
      add_load_row_gradient(ws, x, k, gq.row(r), gqd.row(r), gqdd.row(r), 1.0,
                            &out.inequality_jacobian[row++ * dim]);
    }
  }
}

// A load row's partials at point k, through q = B W, qd = B' W / tf and
// qdd = B'' W / tf^2: dg/dw_c = dg/dq_c B + dg/dqd_c B' / tf + dg/dqdd_c
// B'' / tf^2, and tf enters explicitly through qd and qdd as in the
// integrals.
void StepSegment::add_load_row_gradient(const Workspace& ws, std::span<const double> x,
                                        const PointKinematics& k,
                                        const Eigen::Matrix<double, 1, 5>& d_q,
                                        const Eigen::Matrix<double, 1, 5>& d_qd,
                                        const Eigen::Matrix<double, 1, 5>& d_qdd, double scale,
                                        double* g) const {
  const double tf = ws.tf;
  for (Eigen::Index c = 0; c < kFreeCoordinates; ++c) {
    coordinates_[c].add_gradient(d_q(c) * k.value->row(k.row) + d_qd(c) / tf * k.d1->row(k.row) +
                                     d_qdd(c) / (tf * tf) * k.d2->row(k.row),
                                 scale, x, ws.tf_powers, duration_variable_, g);
  }
  if (duration_variable_ >= 0) {
    g[duration_variable_] +=
        scale * (-d_qd.dot(k.qd.transpose()) - 2 * d_qdd.dot(k.qdd.transpose())) / tf;
  }
}

}  // namespace gaitlab
