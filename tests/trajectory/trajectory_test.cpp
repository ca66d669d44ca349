#include "trajectory/trajectory.hpp"

#include <gtest/gtest.h>

#include "model/dynamics.hpp"
#include "model/kinematics.hpp"
#include "support/compare.hpp"
#include "trajectory/sample_motion.hpp"

namespace gaitlab {
namespace {

using test::matrices_near;

TEST(Trajectory, InverseDynamicsTorquesReproduceTheAccelerations) {
  const FiveLinkModel model;
  const Kinematics k = sample_motion(SampleMotion{});
  const Trajectory traj = with_inverse_dynamics_torques(model, k);
  ASSERT_EQ(traj.size(), k.size());
  for (std::size_t i = 0; i < traj.size(); i += 10) {
    EXPECT_EQ(traj[i].t, k[i].t);
    EXPECT_TRUE(matrices_near(forward_dynamics(model, traj[i].q, traj[i].qd, traj[i].torque),
                              k[i].qdd, 1e-9));
  }
}

TEST(Trajectory, GaitColumnsAreTheGaitMeasuresOfEachSample) {
  const FiveLinkModel model;
  const Trajectory traj = with_inverse_dynamics_torques(model, sample_motion(SampleMotion{}));
  const GaitColumns c = gait_columns(model, traj);
  ASSERT_EQ(c.X1.size(), traj.size());
  const GaitMeasures m = gait_measures(model, traj[37].q);
  EXPECT_EQ(c.X1[37], m.X1);
  EXPECT_EQ(c.X2[37], m.X2);
  EXPECT_EQ(c.Y1[37], m.Y1);
  EXPECT_EQ(c.toe_height[37], m.toe_height);
}

}  // namespace
}  // namespace gaitlab
