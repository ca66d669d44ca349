#include "optim/step_segment.hpp"

#include <cmath>
#include <cstdio>

#include "model/dynamics.hpp"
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

IndexTerms index_terms(bool absolute_work, double smoothing, const Vector5& T, const Vector5& qd) {
  if (!absolute_work) return {T.squaredNorm(), 2.0 * T, Vector5::Zero()};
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

constexpr int kFreeCoordinates = 4;  // th1..th4; th6 is held at 90 deg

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
  for (int c = 0; c < constraint_points(); ++c) {
    basis_.evaluate(
        static_cast<double>(c + 1) / (settings_.intervals * settings_.constraint_refinement), v, d1,
        d2);
    constraint_basis_.row(c) = v;
  }
  const std::vector<double> w = simpson_weights(settings_.intervals, 1.0);
  simpson_unit_ = Eigen::Map<const Eigen::VectorXd>(w.data(), n);
}

int StepSegment::constraints_per_point() const {
  return 3 + (settings_.toe_clearance ? 1 : 0) + (settings_.min_hip_height ? 1 : 0);
}

std::string StepSegment::inequality_name(std::size_t i, double duration) const {
  std::vector<const char*> kinds{"th2 >= th1", "th3 >= th4", "Y1 >= 0"};
  if (settings_.toe_clearance) kinds.push_back("toe height >= 0");
  if (settings_.min_hip_height) kinds.push_back("hip height >= minimum");
  const std::size_t per = kinds.size();
  const double t = duration * static_cast<double>(i / per + 1) /
                   (settings_.intervals * settings_.constraint_refinement);
  char when[32];
  std::snprintf(when, sizeof when, " at t = %.4g s", t);
  return kinds[i % per] + std::string(when);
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

void StepSegment::evaluate(std::span<const double> x, bool gradients, int dim,
                           Integrals& out_integrals, NlpEvaluation& out) const {
  const SegmentSettings& s = settings_;
  const int n = settings_.intervals + 1, nb = basis_.size();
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
  const ModelParameters& p = model_.parameters();

  // I = sum_i s_i phi_i, s_i = tf * Simpson's unit weight; the same for the
  // speed error. Each node's sines and cosines are kept for the path
  // constraints there. (Workspace is local: evaluate() runs concurrently
  // from multi-start threads.)
  std::vector<LinkTrig> node_trig(n);
  double energy = 0, speed_error = 0;
  Eigen::Matrix<double, Eigen::Dynamic, 5> GQ, GQD, GQDD, SQ, SQD;  // s_i d(.)_i/d(q, qd, qdd)
  double d_energy_d_tf = 0, d_speed_d_tf = 0;  // through qd and qdd at fixed weights
  const bool tracking = s.tracked_speed.has_value();
  if (gradients) {
    GQ.resize(n, 5);
    GQD.resize(n, 5);
    GQDD.resize(n, 5);
    if (tracking) {
      SQ.setZero(n, 5);
      SQD.setZero(n, 5);
    }
  }
  for (int i = 0; i < n; ++i) {
    const Vector5 qd = QD.row(i).transpose(), qdd = QDD.row(i).transpose();
    const LinkTrig& trig = node_trig[i] = link_trig(Q.row(i).transpose());
    const double w = tf * simpson_unit_(i);
    if (tracking) {
      // dX1/dt = -L1 sin(th1) thd1 - L2 sin(th2) thd2 (the hip's forward speed).
      const double e = -p.L1 * trig.sin_q(kLink1) * qd(kLink1) -
                       p.L2 * trig.sin_q(kLink2) * qd(kLink2) - *s.tracked_speed;
      speed_error += w * e * e;
      if (gradients) {
        SQ(i, kLink1) = w * 2 * e * (-p.L1 * trig.cos_q(kLink1) * qd(kLink1));
        SQ(i, kLink2) = w * 2 * e * (-p.L2 * trig.cos_q(kLink2) * qd(kLink2));
        SQD(i, kLink1) = w * 2 * e * (-p.L1 * trig.sin_q(kLink1));
        SQD(i, kLink2) = w * 2 * e * (-p.L2 * trig.sin_q(kLink2));
        d_speed_d_tf += -SQD.row(i).dot(qd.transpose()) / tf;
      }
    }
    if (!gradients) {
      const Vector5 T = inverse_dynamics(model_, trig, qd, qdd);
      energy += w * index_terms(s.absolute_work, s.power_smoothing, T, qd).value;
      continue;
    }
    const InverseDynamicsDerivatives D = inverse_dynamics_derivatives(model_, trig, qd, qdd);
    const Vector5 T = torque_map() * D.generalized;
    const IndexTerms phi = index_terms(s.absolute_work, s.power_smoothing, T, qd);
    energy += w * phi.value;
    // dphi/dQ = dphi/dT . dT/dQ (row vector), then through the dynamics.
    const Eigen::Matrix<double, 1, 5> by_Q = phi.d_torque.transpose() * torque_map();
    const Eigen::Matrix<double, 1, 5> gq = by_Q * D.d_angles;
    const Eigen::Matrix<double, 1, 5> gqd = by_Q * D.d_rates + phi.d_rate.transpose();
    const Eigen::Matrix<double, 1, 5> gqdd = by_Q * D.d_accelerations;
    GQ.row(i) = w * gq;
    GQD.row(i) = w * gqd;
    GQDD.row(i) = w * gqdd;
    d_energy_d_tf += w * (-gqd.dot(qd) - 2.0 * gqdd.dot(qdd)) / tf;
  }
  out_integrals.energy = energy;
  out_integrals.speed_error = speed_error;

  // Path constraints (g <= 0) at the interior constraint points.
  const ChainPoint ankle = swing_ankle_point(model_), hip = hip_point(model_);
  const int r = s.constraint_refinement;
  std::vector<LinkTrig> constraint_trig(constraint_points());
  for (int c = 0; c < constraint_points(); ++c) {
    // Every r-th constraint point is a quadrature node: reuse its trig.
    const bool at_node = (c + 1) % r == 0;
    const Vector5 q = at_node ? Vector5(Q.row((c + 1) / r).transpose())
                              : Vector5((constraint_basis_.row(c) * W).transpose());
    const LinkTrig& trig = constraint_trig[c] = at_node ? node_trig[(c + 1) / r] : link_trig(q);
    out.inequality.push_back(q(kLink1) - q(kLink2));
    out.inequality.push_back(q(kLink4) - q(kLink3));
    const double Y1 = position(ankle, trig).y();
    out.inequality.push_back(-Y1);
    if (s.toe_clearance) out.inequality.push_back(-(Y1 - p.L5 * trig.cos_q(kLink4)));
    if (s.min_hip_height) out.inequality.push_back(*s.min_hip_height - position(hip, trig).y());
  }
  if (!gradients) return;

  // Integrals: d/dW per coordinate, then through the weights to x.
  const auto integral_gradient = [&](const auto& gq, const auto& gqd, const auto* gqdd,
                                     double explicit_tf, double value, std::vector<double>& grad) {
    grad.assign(dim, 0.0);
    Eigen::Matrix<double, Eigen::Dynamic, 5> dW =
        basis_value_.transpose() * gq + basis_d1_.transpose() * gqd / tf;
    if (gqdd) dW += basis_d2_.transpose() * (*gqdd) / (tf * tf);
    for (Eigen::Index j = 0; j < kFreeCoordinates; ++j) {
      coordinates_[j].add_gradient(dW.col(j), 1.0, x, tf_powers, duration_variable_, grad.data());
    }
    // Simpson's weights scale with the duration.
    if (duration_variable_ >= 0) grad[duration_variable_] += explicit_tf + value / tf;
  };
  integral_gradient(GQ, GQD, &GQDD, d_energy_d_tf, energy, out_integrals.d_energy);
  if (tracking) {
    integral_gradient(SQ, SQD,
                      static_cast<const Eigen::Matrix<double, Eigen::Dynamic, 5>*>(nullptr),
                      d_speed_d_tf, speed_error, out_integrals.d_speed_error);
  }

  // Path constraints: g(q_c) with q_cj = B_c . w_j.
  const Eigen::Matrix<double, 1, 5> zero = Eigen::Matrix<double, 1, 5>::Zero();
  std::size_t row = out.inequality_jacobian.size() / dim;
  out.inequality_jacobian.resize(out.inequality.size() * dim, 0.0);
  const auto point_row = [&](int c, const Eigen::Matrix<double, 1, 5>& dg_dq) {
    double* g = &out.inequality_jacobian[row++ * dim];
    for (Eigen::Index j = 0; j < kFreeCoordinates; ++j) {
      if (dg_dq(j) == 0) continue;
      coordinates_[j].add_gradient(constraint_basis_.row(c), dg_dq(j), x, tf_powers,
                                   duration_variable_, g);
    }
  };
  for (int c = 0; c < constraint_points(); ++c) {
    const LinkTrig& trig = constraint_trig[c];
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
    if (s.toe_clearance) {
      Eigen::Matrix<double, 1, 5> dtoe = dY1;
      dtoe(kLink4) += p.L5 * trig.sin_q(kLink4);
      point_row(c, -dtoe);
    }
    if (s.min_hip_height) point_row(c, -jacobian(hip, trig).row(1));
  }
}

}  // namespace gaitlab
