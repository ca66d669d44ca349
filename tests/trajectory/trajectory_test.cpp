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

TEST(Trajectory, ThreadsShareTheSamplesWithoutChangingABit) {
  // 10,001 samples: three of the 4,096-sample blocks the threads share.
  const FiveLinkModel model;
  SampleMotion motion;
  motion.duration = 10;
  motion.rate = 1000;
  const Kinematics k = sample_motion(motion);
  const Trajectory one = with_inverse_dynamics_torques(model, k, 1);
  const GaitColumns gait_one = gait_columns(model, one, 1);
  for (unsigned threads : {2u, 3u, 0u}) {
    const Trajectory many = with_inverse_dynamics_torques(model, k, threads);
    Trajectory in_place;
    for (const KinematicSample& s : k) in_place.push_back({s, Vector5::Constant(7)});
    set_inverse_dynamics_torques(model, in_place, threads);
    const GaitColumns gait = gait_columns(model, many, threads);
    ASSERT_EQ(many.size(), one.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
      ASSERT_EQ(many[i].torque, one[i].torque) << i;  // exact: the same arithmetic per sample
      ASSERT_EQ(in_place[i].torque, one[i].torque) << i;
      ASSERT_EQ(many[i].qdd, k[i].qdd) << i;
    }
    EXPECT_EQ(gait.X1, gait_one.X1);
    EXPECT_EQ(gait.X2, gait_one.X2);
    EXPECT_EQ(gait.Y1, gait_one.Y1);
    EXPECT_EQ(gait.toe_height, gait_one.toe_height);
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
