// The chain's relative joint angles, from the ground out: the coordinates a
// tool with joint-relative coordinates (OpenSim's pin joints) uses for the
// five-link model, and the exact map between them and the spec's absolute
// angles q (spec: "Generalized coordinates", "Joint torques").
//
// Each body's frame has its y axis along the link's angle direction u(th)
// (the HAT's: from the hip to its COM), so with every absolute angle at
// 90 deg (upright) every frame is aligned with the ground's. The joint
// angles, in the chain's order (ankle, stance knee, stance hip, swing hip,
// swing knee), are
//   phi_ankle = th1 - pi/2, phi_knee1 = th2 - th1, phi_hip1 = th6 - th2,
//   phi_hip2  = th3 - th6,  phi_knee2 = th4 - th3,
// each the rotation of the child body relative to its parent, positive
// counter-clockwise. The spec's actuators act exactly between these bodies
// (T1 ground -> shank1, T2 shank1 -> thigh1, T6 thigh1 -> HAT, T3 HAT ->
// thigh2, T4 thigh2 -> shank2), so the generalized force conjugate to each
// joint angle is that joint's torque: sum_j T_j dphi_j = Q . dq, with Q the
// spec's generalized forces. No torque changes sign or value in the map.
#pragma once

#include <array>

#include "model/types.hpp"

namespace gaitlab {

// Indices of the chain's joints in a JointVector.
inline constexpr Eigen::Index kStanceAnkle = 0;  // T1
inline constexpr Eigen::Index kStanceKnee = 1;   // T2
inline constexpr Eigen::Index kStanceHip = 2;    // T6
inline constexpr Eigen::Index kSwingHip = 3;     // T3
inline constexpr Eigen::Index kSwingKnee = 4;    // T4

// The index in q and T order (kLink1 ...) of each chain joint's torque.
inline constexpr std::array<Eigen::Index, 5> kChainTorque = {kLink1, kLink2, kLink6, kLink3,
                                                             kLink4};

// Joint angles (rad) of absolute angles q (rad), and back; the two are
// inverse maps (exact but for the rounding of five sums).
Vector5 joint_angles(const Vector5& q);
Vector5 absolute_angles(const Vector5& joint);
// The same for rates and accelerations (no offset).
Vector5 joint_rates(const Vector5& qd);
Vector5 absolute_rates(const Vector5& joint_rates);

// Torques (T order: T1, T2, T3, T4, T6) in chain order, and back.
Vector5 chain_torques(const Vector5& torques);
Vector5 torques_from_chain(const Vector5& chain);

}  // namespace gaitlab
