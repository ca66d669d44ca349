// Equations of motion of the five-link model in single stance with the stance
// foot pinned (spec: "Equations of motion"):  M(q) qdd + c(q, qd) + g(q) = Q,
// and the map between generalized forces Q and joint torques T. Free
// functions on fixed-size types: no allocation, no I/O, safe on a hot path.
#pragma once

#include "model/five_link_model.hpp"
#include "model/link_trig.hpp"
#include "model/types.hpp"

namespace gaitlab {

// M(q), 5x5 symmetric positive definite, kg m^2; also from precomputed
// link_trig(q).
Matrix5 mass_matrix(const FiveLinkModel& model, const Vector5& q);
Matrix5 mass_matrix(const FiveLinkModel& model, const LinkTrig& trig);
// c(q, qd): Coriolis and centripetal terms, N m; quadratic in qd.
Vector5 velocity_terms(const FiveLinkModel& model, const Vector5& q, const Vector5& qd);
// g(q) = dV/dq: gravity terms, N m.
Vector5 gravity_terms(const FiveLinkModel& model, const Vector5& q);

// Q from T (spec): Q1 = T1 - T2, Q2 = T2 - T6, Q3 = T3 - T4, Q4 = T4,
// Q6 = T6 - T3. Both in q order.
Vector5 generalized_forces(const Vector5& torques);
// T from Q, the inverse map: T4 = Q4, T3 = Q3 + Q4, T6 = Q6 + T3,
// T2 = Q2 + T6, T1 = Q1 + T2.
Vector5 joint_torques(const Vector5& generalized);

// (q, qd, qdd) -> generalized forces Q = M qdd + c + g, N m.
Vector5 inverse_dynamics_generalized(const FiveLinkModel& model, const Vector5& q,
                                     const Vector5& qd, const Vector5& qdd);
// (q, qd, qdd) -> joint torques T (T1, T2, T3, T4, T6), N m.
Vector5 inverse_dynamics(const FiveLinkModel& model, const Vector5& q, const Vector5& qd,
                         const Vector5& qdd);

// The same three from precomputed link_trig(q), for callers that also need
// kinematics at the state or ask for one state several times.
Vector5 inverse_dynamics_generalized(const FiveLinkModel& model, const LinkTrig& trig,
                                     const Vector5& qd, const Vector5& qdd);
Vector5 inverse_dynamics(const FiveLinkModel& model, const LinkTrig& trig, const Vector5& qd,
                         const Vector5& qdd);
// Partial derivatives of Q = M qdd + c + g, for gradient-based optimizers:
// dQ/dq, dQ/dqd and dQ/dqdd = M (entry (j, k) = dQ_j / d(.)_k).
struct InverseDynamicsDerivatives {
  Vector5 generalized;  // Q itself
  Matrix5 d_angles;
  Matrix5 d_rates;
  Matrix5 d_accelerations;
};
InverseDynamicsDerivatives inverse_dynamics_derivatives(const FiveLinkModel& model,
                                                        const Vector5& q, const Vector5& qd,
                                                        const Vector5& qdd);
InverseDynamicsDerivatives inverse_dynamics_derivatives(const FiveLinkModel& model,
                                                        const LinkTrig& trig, const Vector5& qd,
                                                        const Vector5& qdd);

// dT/dQ of joint_torques(): the constant lower-triangular summation matrix,
// so that dT/dx = torque_map() * dQ/dx.
const Matrix5& torque_map();

// (q, qd, T) -> qdd by a Cholesky solve of M qdd = Q(T) - c - g, rad/s^2.
// Non-finite inputs give non-finite output (no throw), so an integrator can
// treat them as a failed step.
Vector5 forward_dynamics(const FiveLinkModel& model, const Vector5& q, const Vector5& qd,
                         const Vector5& torques);
Vector5 forward_dynamics(const FiveLinkModel& model, const LinkTrig& trig, const Vector5& qd,
                         const Vector5& torques);

}  // namespace gaitlab
