#include "trajectory/trajectory.hpp"

#include "model/dynamics.hpp"
#include "model/kinematics.hpp"

namespace gaitlab {

Trajectory with_inverse_dynamics_torques(const FiveLinkModel& model, const Kinematics& kinematics) {
  Trajectory out;
  out.reserve(kinematics.size());
  for (const KinematicSample& k : kinematics) {
    out.push_back({k, inverse_dynamics(model, k.q, k.qd, k.qdd)});
  }
  return out;
}

GaitColumns gait_columns(const FiveLinkModel& model, const Trajectory& trajectory) {
  GaitColumns c;
  for (const TrajectorySample& s : trajectory) {
    const GaitMeasures m = gait_measures(model, s.q);
    c.X1.push_back(m.X1);
    c.X2.push_back(m.X2);
    c.Y1.push_back(m.Y1);
    c.toe_height.push_back(m.toe_height);
  }
  return c;
}

}  // namespace gaitlab
