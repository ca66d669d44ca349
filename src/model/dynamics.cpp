#include "model/dynamics.hpp"

#include <cmath>
#include "model/link_trig.hpp"

namespace gaitlab {
namespace {

// sum_k C_jk [cos(th_j - th_k) x_k + sin(th_j - th_k) y_k], the shape of both
// M qdd (x = qdd, y = 0) and the velocity terms (x = 0, y = qd^2). Expanding
// the differences, cos(a - b) = ca cb + sa sb and sin(a - b) = sa cb - ca sb,
// turns it into two products with the constant C instead of building M:
//   = c_j (C (c.x - s.y))_j + s_j (C (s.x + c.y))_j.
Vector5 coupled(const FiveLinkModel& model, const LinkTrig& t, const Vector5& x, const Vector5& y) {
  const Matrix5& C = model.inertia_coupling();
  const Vector5 a = t.cos_q.cwiseProduct(x) - t.sin_q.cwiseProduct(y);
  const Vector5 b = t.sin_q.cwiseProduct(x) + t.cos_q.cwiseProduct(y);
  return t.cos_q.cwiseProduct(C * a) + t.sin_q.cwiseProduct(C * b);
}

Matrix5 mass_matrix_from(const FiveLinkModel& model, const LinkTrig& t) {
  // M_jk = C_jk cos(th_j - th_k) (docs/model.md).
  return model.inertia_coupling().cwiseProduct(t.cos_q * t.cos_q.transpose() +
                                               t.sin_q * t.sin_q.transpose());
}

// Euler-Lagrange with M_jk = C_jk cos(th_j - th_k) (docs/model.md):
//   c_j = sum_k C_jk sin(th_j - th_k) thd_k^2,   g_j = G_j cos th_j.
Vector5 bias_terms(const FiveLinkModel& model, const LinkTrig& t, const Vector5& qd) {
  return coupled(model, t, Vector5::Zero(), qd.cwiseAbs2()) +
         model.gravity_moments().cwiseProduct(t.cos_q);
}

// Solves M x = b for the SPD M whose lower triangle is given (the upper is
// never read), by Cholesky M = L L^T, overwriting that triangle with L. Written out for the fixed
// 5x5 case because this is the ODE right-hand side's inner loop: Eigen::LLT<Matrix5> also estimates
// the L1 norm and runs dynamic-size loops (docs/performance.md); reciprocal pivots keep divisions
// out of the solves. A non-positive pivot yields NaN, which callers treat as a failed step.
Vector5 cholesky_solve(Matrix5& L, Vector5 x) {
  Vector5 inverse_pivot;
  for (Eigen::Index j = 0; j < 5; ++j) {
    double d = L(j, j);
    for (Eigen::Index k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    inverse_pivot(j) = 1.0 / std::sqrt(d);
    for (Eigen::Index i = j + 1; i < 5; ++i) {
      double s = L(i, j);
      for (Eigen::Index k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s * inverse_pivot(j);
    }
  }
  for (Eigen::Index i = 0; i < 5; ++i) {  // L y = b
    double s = x(i);
    for (Eigen::Index k = 0; k < i; ++k) s -= L(i, k) * x(k);
    x(i) = s * inverse_pivot(i);
  }
  for (Eigen::Index i = 4; i >= 0; --i) {  // L^T x = y
    double s = x(i);
    for (Eigen::Index k = i + 1; k < 5; ++k) s -= L(k, i) * x(k);
    x(i) = s * inverse_pivot(i);
  }
  return x;
}

}  // namespace

Matrix5 mass_matrix(const FiveLinkModel& model, const Vector5& q) {
  return mass_matrix_from(model, link_trig(q));
}

Matrix5 mass_matrix(const FiveLinkModel& model, const LinkTrig& t) {
  return mass_matrix_from(model, t);
}

Vector5 velocity_terms(const FiveLinkModel& model, const Vector5& q, const Vector5& qd) {
  return coupled(model, link_trig(q), Vector5::Zero(), qd.cwiseAbs2());
}

Vector5 gravity_terms(const FiveLinkModel& model, const Vector5& q) {
  return model.gravity_moments().cwiseProduct(link_trig(q).cos_q);
}

Vector5 generalized_forces(const Vector5& T) {
  Vector5 Q;
  Q(kLink1) = T(kLink1) - T(kLink2);
  Q(kLink2) = T(kLink2) - T(kLink6);
  Q(kLink3) = T(kLink3) - T(kLink4);
  Q(kLink4) = T(kLink4);
  Q(kLink6) = T(kLink6) - T(kLink3);
  return Q;
}

Vector5 joint_torques(const Vector5& Q) {
  // Summed from the chain's free end (swing shank) back to the ground.
  Vector5 T;
  T(kLink4) = Q(kLink4);
  T(kLink3) = Q(kLink3) + T(kLink4);
  T(kLink6) = Q(kLink6) + T(kLink3);
  T(kLink2) = Q(kLink2) + T(kLink6);
  T(kLink1) = Q(kLink1) + T(kLink2);
  return T;
}

Vector5 inverse_dynamics_generalized(const FiveLinkModel& model, const LinkTrig& t,
                                     const Vector5& qd, const Vector5& qdd) {
  return coupled(model, t, qdd, qd.cwiseAbs2()) + model.gravity_moments().cwiseProduct(t.cos_q);
}

Vector5 inverse_dynamics_generalized(const FiveLinkModel& model, const Vector5& q,
                                     const Vector5& qd, const Vector5& qdd) {
  return inverse_dynamics_generalized(model, link_trig(q), qd, qdd);
}

Vector5 inverse_dynamics(const FiveLinkModel& model, const LinkTrig& t, const Vector5& qd,
                         const Vector5& qdd) {
  return joint_torques(inverse_dynamics_generalized(model, t, qd, qdd));
}

Vector5 inverse_dynamics(const FiveLinkModel& model, const Vector5& q, const Vector5& qd,
                         const Vector5& qdd) {
  return inverse_dynamics(model, link_trig(q), qd, qdd);
}

InverseDynamicsDerivatives inverse_dynamics_derivatives(const FiveLinkModel& model,
                                                        const Vector5& q, const Vector5& qd,
                                                        const Vector5& qdd) {
  return inverse_dynamics_derivatives(model, link_trig(q), qd, qdd);
}

InverseDynamicsDerivatives inverse_dynamics_derivatives(const FiveLinkModel& model,
                                                        const LinkTrig& t, const Vector5& qd,
                                                        const Vector5& qdd) {
  // Q_j = sum_k C_jk [cos(d_jk) qdd_k + sin(d_jk) qd_k^2] + G_j cos th_j,
  // d_jk = th_j - th_k. Differentiating (docs/model.md, "Equations of motion"):
  //   dQ_j/dqdd_k = C_jk cos d_jk = M_jk,   dQ_j/dqd_k = 2 C_jk sin d_jk qd_k,
  //   dQ_j/dth_l  = C_jl [sin d_jl qdd_l - cos d_jl qd_l^2]  (l != j),
  //   dQ_j/dth_j  = -sum_{l != j} dQ_j/dth_l - G_j sin th_j.
  const Matrix5& C = model.inertia_coupling();
  const Matrix5 cos_diff = t.cos_q * t.cos_q.transpose() + t.sin_q * t.sin_q.transpose();
  const Matrix5 sin_diff = t.sin_q * t.cos_q.transpose() - t.cos_q * t.sin_q.transpose();
  const Vector5 w = qd.cwiseAbs2();

  InverseDynamicsDerivatives d;
  d.d_accelerations = C.cwiseProduct(cos_diff);
  d.d_rates = 2.0 * C.cwiseProduct(sin_diff) * qd.asDiagonal();
  d.d_angles =
      C.cwiseProduct(sin_diff) * qdd.asDiagonal() - C.cwiseProduct(cos_diff) * w.asDiagonal();
  d.d_angles.diagonal().setZero();
  const Vector5 off_diagonal_sums = d.d_angles.rowwise().sum();
  d.d_angles.diagonal() = -off_diagonal_sums - model.gravity_moments().cwiseProduct(t.sin_q);
  d.generalized = d.d_accelerations * qdd + C.cwiseProduct(sin_diff) * w +
                  model.gravity_moments().cwiseProduct(t.cos_q);
  return d;
}

const Matrix5& torque_map() {
  // Columns are joint_torques() of unit generalized forces.
  static const Matrix5 map = [] {
    Matrix5 m;
    for (Eigen::Index k = 0; k < 5; ++k) m.col(k) = joint_torques(Vector5::Unit(k));
    return m;
  }();
  return map;
}

Vector5 forward_dynamics(const FiveLinkModel& model, const Vector5& q, const Vector5& qd,
                         const Vector5& torques) {
  return forward_dynamics(model, link_trig(q), qd, torques);
}

Vector5 forward_dynamics(const FiveLinkModel& model, const LinkTrig& t, const Vector5& qd,
                         const Vector5& torques) {
  const Vector5 rhs = generalized_forces(torques) - bias_terms(model, t, qd);
  // M is SPD for any valid parameter set (a positive kinetic energy for every
  // nonzero qd), so the unpivoted Cholesky factor exists.
  // The solve reads only the lower triangle of M, so only that is built.
  const Matrix5& C = model.inertia_coupling();
  Matrix5 M;
  for (Eigen::Index k = 0; k < 5; ++k) {
    for (Eigen::Index j = k; j < 5; ++j) {
      M(j, k) = C(j, k) * (t.cos_q(j) * t.cos_q(k) + t.sin_q(j) * t.sin_q(k));
    }
  }
  return cholesky_solve(M, rhs);
}

}  // namespace gaitlab
