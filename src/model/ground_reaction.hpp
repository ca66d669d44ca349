// The ground's reaction on a flat, massless foot at the ankle (spec
// extension "Ground contact", docs/spec-extensions.md): the force the body's
// motion needs, where it acts (the centre of pressure) and the friction it
// needs, and the constraints a foot resting on the ground puts on them.
// Free functions on fixed-size types, like the dynamics: no allocation, no
// I/O. Written per foot, so that double stance's two feet reuse them.
#pragma once

#include <array>

#include <Eigen/Core>

#include "model/five_link_model.hpp"
#include "model/link_trig.hpp"
#include "model/types.hpp"

namespace gaitlab {

// A flat foot on the ground: how far it reaches behind and in front of its
// ankle, m. The ankle is at ground level (spec: the shank includes the
// foot's height), so the sole runs from x = -heel to x = toe.
struct FootGeometry {
  double heel;
  double toe;
  double length() const { return heel + toe; }
};
FootGeometry stance_foot(const ModelParameters& p);  // heel0, L0
FootGeometry swing_foot(const ModelParameters& p);   // heel5, L5

// F = sum_b m_b a_b + M g e_y, N: the body's rate of momentum minus its
// weight, which in single stance the ground supplies through the stance
// foot (x forward, y up; Fy = M g standing still). With the mass levers
// (FiveLinkModel::mass_levers, Lambda), M c = sum_j Lambda_j u(th_j), so
//   Fx = sum_j Lambda_j (-sin th_j thdd_j - cos th_j thd_j^2)
//   Fy = sum_j Lambda_j ( cos th_j thdd_j - sin th_j thd_j^2) + M g.
Vector2 ground_force(const FiveLinkModel& model, const LinkTrig& trig, const Vector5& qd,
                     const Vector5& qdd);
Vector2 ground_force(const FiveLinkModel& model, const Vector5& q, const Vector5& qd,
                     const Vector5& qdd);

// F and its partial derivatives (2x5 each; entry (i, k) = dF_i / d(.)_k),
// for the optimizer's contact rows.
struct GroundForceDerivatives {
  Vector2 force;
  Eigen::Matrix<double, 2, 5> d_angles;
  Eigen::Matrix<double, 2, 5> d_rates;
  Eigen::Matrix<double, 2, 5> d_accelerations;
};
GroundForceDerivatives ground_force_derivatives(const FiveLinkModel& model, const LinkTrig& trig,
                                                const Vector5& qd, const Vector5& qdd);

// What one foot carries: the ground's force on it and the torque its ankle
// actuator applies to the shank above (T1 for the stance foot). The foot
// is massless, so the ground's moment about the ankle balances that
// torque: x_p Fy = T1, the centre of pressure x_p forward of the ankle.
struct FootLoad {
  Vector2 force;        // N, (Fx, Fy), from the ground on the foot
  double ankle_torque;  // N m
  // x_p = T1 / Fy, m; not finite where Fy = 0 (the foot carries nothing).
  double centre_of_pressure() const { return ankle_torque / force.y(); }
  // |Fx| / Fy, the friction coefficient the load needs; not finite at Fy = 0.
  double friction_needed() const;
};

// The stance foot in single stance: ground_force and T1 by inverse dynamics.
FootLoad stance_foot_load(const FiveLinkModel& model, const Vector5& q, const Vector5& qd,
                          const Vector5& qdd);
// The same with T1 given (the direct side's applied torque, qdd computed).
FootLoad stance_foot_load(const FiveLinkModel& model, const LinkTrig& trig, const Vector5& qd,
                          const Vector5& qdd, double ankle_torque);

// A foot's contact constraints, g <= 0 when each holds, written without
// dividing by Fy (docs/spec-extensions.md, "The foot on the ground"):
//   normal_force  (F_min - Fy) / W                        the foot stays down
//   pressure      ((T1 - c Fy)^2 - (h Fy)^2) / (W h)^2    -heel <= x_p <= toe
//   friction      (Fx^2 - (mu Fy)^2) / W^2                |Fx| <= mu Fy
// with c = (toe - heel) / 2 the sole's middle and h = (toe + heel) / 2 its
// half-length. Given Fy >= F_min >= 0 (the first row), each squared row
// holds exactly when its two-sided bound does: |T1 - c Fy| <= h Fy, |Fx| <=
// mu Fy. One smooth row for each two-sided bound, as the torque limits'
// (T/limit)^2 - 1, so the optimizer carries three rows per point, not five.
// W = M g scales forces, so that one tolerance (1e-6) means about the same
// in each row: 1e-6 of body weight, 1e-6 of the half-sole times weight.
enum ContactRow { kNormalForce, kPressure, kFriction };
inline constexpr int kContactRows = 3;

struct ContactLimits {
  FootGeometry foot;
  double mu;                // friction coefficient
  double min_normal_force;  // N
  double weight;            // N, W = M g: the rows' unit
};
// The stance foot's limits from the model's parameters; the minimum normal
// force as a fraction of body weight.
ContactLimits stance_contact_limits(const FiveLinkModel& model, double min_normal_force_bw);

using ContactConstraints = std::array<double, kContactRows>;
ContactConstraints contact_constraints(const ContactLimits& limits, const FootLoad& load);
// d g / d(Fx, Fy, T1) at the load: rows as ContactRow, columns Fx, Fy, T1.
Eigen::Matrix<double, kContactRows, 3> contact_constraint_jacobian(const ContactLimits& limits,
                                                                   const FootLoad& load);

}  // namespace gaitlab
