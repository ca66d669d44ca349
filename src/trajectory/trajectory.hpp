// Sampled motions of the model: kinematics alone (what a motion-capture file
// or a plan provides) and full trajectories with the joint torques, the two
// halves of the spec's CSV schema ("Trajectory file").
#pragma once

#include <vector>

#include "model/five_link_model.hpp"
#include "model/types.hpp"

namespace gaitlab {

// One instant: time (s), angles (rad), rates (rad/s), accelerations (rad/s^2),
// each in q order (th1, th2, th3, th4, th6).
struct KinematicSample {
  double t;
  Vector5 q;
  Vector5 qd;
  Vector5 qdd;
};

// A kinematic sample with the joint torques (N m) in T order (T1, T2, T3, T4, T6).
struct TrajectorySample : KinematicSample {
  Vector5 torque;
};

using Kinematics = std::vector<KinematicSample>;
using Trajectory = std::vector<TrajectorySample>;

// The inverse-dynamics approach on a sampled motion: each sample's torques
// from the model's equations of motion (spec: "Equations of motion").
// threads share the samples (0: every core); each sample's arithmetic is the
// same on any thread, so the result does not depend on them.
Trajectory with_inverse_dynamics_torques(const FiveLinkModel& model, const Kinematics& kinematics,
                                         unsigned threads = 1);
// The same in place, on samples whose kinematics are set: a large record
// is not held twice.
void set_inverse_dynamics_torques(const FiveLinkModel& model, Trajectory& trajectory,
                                  unsigned threads = 1);

// The paper's displacements at every sample (X1, X2, Y1, swing-toe height)
// and the stance foot's reaction (model/ground_reaction.hpp: the ground's
// force, N, and the centre of pressure, m forward of the stance ankle, from
// the sample's T1, q, qd, qdd), as the optional columns that follow the
// schema's own.
struct GaitColumns {
  std::vector<double> X1;
  std::vector<double> X2;
  std::vector<double> Y1;
  std::vector<double> toe_height;
  std::vector<double> ground_force_x;
  std::vector<double> ground_force_y;
  // T1 / Fy; 0 where Fy is exactly 0 (no load, no centre); meaningless
  // where Fy < 0 (the ground would have to pull the foot down).
  std::vector<double> centre_of_pressure;
};
GaitColumns gait_columns(const FiveLinkModel& model, const Trajectory& trajectory,
                         unsigned threads = 1);

}  // namespace gaitlab
