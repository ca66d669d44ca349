// Positions and velocities of the model's joints, centres of mass and swing
// toe, the paper's displacements X1, X2, Y1, and the energies (spec:
// "Generalized coordinates"). Free functions on a const model; no allocation.
#pragma once

#include <Eigen/Core>

#include "model/five_link_model.hpp"
#include "model/link_trig.hpp"
#include "model/types.hpp"

namespace gaitlab {

// The model's named points, in metres (positions) or m/s (velocities), with
// the stance ankle A1 at the origin.
struct Landmarks {
  Vector2 stance_ankle;  // A1
  Vector2 stance_knee;   // K1 = A1 + L1 u(th1)
  Vector2 hip;           // H  = K1 + L2 u(th2)
  Vector2 swing_knee;    // K2 = H  - L3 u(th3)
  Vector2 swing_ankle;   // A2 = K2 - L4 u(th4)
  Vector2 swing_toe;     // T2 = A2 + L5 (sin th4, -cos th4)
};

// A point fixed on the chain, p(q) = sum_j lever_j u(th_j) from the stance
// ankle (m): the hip has levers (L1, L2, 0, 0, 0), the swing ankle
// (L1, L2, -L3, -L4, 0). What the optimizer's touchdown conditions need.
struct ChainPoint {
  Vector5 lever;
};
ChainPoint hip_point(const FiveLinkModel& model);
ChainPoint swing_ankle_point(const FiveLinkModel& model);

Vector2 position(const ChainPoint& point, const Vector5& q);
Vector2 position(const ChainPoint& point, const LinkTrig& trig);
// dp/dq (2x5, m/rad): the velocity is jacobian * qd.
Eigen::Matrix<double, 2, 5> jacobian(const ChainPoint& point, const Vector5& q);
Eigen::Matrix<double, 2, 5> jacobian(const ChainPoint& point, const LinkTrig& trig);
// d(jacobian * qd)/dq (2x5): how the point's velocity changes with the angles.
Eigen::Matrix<double, 2, 5> velocity_angle_derivative(const ChainPoint& point, const Vector5& q,
                                                      const Vector5& qd);

// COM of each body as the columns of a 2x5 matrix, bodies in q order.
using BodyPoints = Eigen::Matrix<double, 2, 5>;

Landmarks landmark_positions(const FiveLinkModel& model, const Vector5& q);
Landmarks landmark_velocities(const FiveLinkModel& model, const Vector5& q, const Vector5& qd);

BodyPoints com_positions(const FiveLinkModel& model, const Vector5& q);
BodyPoints com_velocities(const FiveLinkModel& model, const Vector5& q, const Vector5& qd);

// Whole-body COM (massless feet contribute nothing).
Vector2 body_com(const FiveLinkModel& model, const Vector5& q);
Vector2 body_com_velocity(const FiveLinkModel& model, const Vector5& q, const Vector5& qd);

// The paper's displacements (spec: "The paper's displacements"), in metres.
struct GaitMeasures {
  double X1;          // hip forward position H.x
  double X2;          // distance between the feet A2.x - A1.x
  double Y1;          // swing-ankle height A2.y
  double toe_height;  // swing-toe height T2.y
};
GaitMeasures gait_measures(const FiveLinkModel& model, const Vector5& q);

// Kinetic energy (J) summed from each body's COM velocity and spin, so that
// it checks the mass matrix rather than being computed from it.
double kinetic_energy(const FiveLinkModel& model, const Vector5& q, const Vector5& qd);
// Potential energy (J), zero at ground level y = 0.
double potential_energy(const FiveLinkModel& model, const Vector5& q);

// Rate (rad/s) of each actuator's joint, in T order (T1, T2, T3, T4, T6): its
// second body's angular velocity relative to its first (spec: "Joint
// torques"). Linear in qd; its transpose is the map from T to Q.
Vector5 actuator_rates(const Vector5& qd);

// Power (W) of each actuator, in T order: torque times actuator rate. The sum
// equals Q . qd.
Vector5 actuator_powers(const Vector5& qd, const Vector5& torques);

}  // namespace gaitlab
