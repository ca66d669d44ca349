#include "trajectory/trajectory.hpp"

#include <algorithm>

#include "model/dynamics.hpp"
#include "model/ground_reaction.hpp"
#include "model/kinematics.hpp"
#include "parallel/parallel_for.hpp"

namespace gaitlab {

namespace {

// Samples per task: enough to make a task's start cost nothing beside it.
constexpr std::size_t kSamplesPerTask = 4096;

// Calls at(i) for every sample index, in blocks shared by the threads.
template <typename At>
void for_each_sample(std::size_t count, unsigned threads, At&& at) {
  const std::size_t blocks = (count + kSamplesPerTask - 1) / kSamplesPerTask;
  parallel_for(blocks, threads, [&](std::size_t b) {
    const std::size_t end = std::min(count, (b + 1) * kSamplesPerTask);
    for (std::size_t i = b * kSamplesPerTask; i < end; ++i) at(i);
  });
}

}  // namespace

Trajectory with_inverse_dynamics_torques(const FiveLinkModel& model, const Kinematics& kinematics,
                                         unsigned threads) {
  Trajectory out;
  out.reserve(kinematics.size());
  for (const KinematicSample& k : kinematics) out.push_back({k, Vector5::Zero()});
  set_inverse_dynamics_torques(model, out, threads);
  return out;
}

void set_inverse_dynamics_torques(const FiveLinkModel& model, Trajectory& trajectory,
                                  unsigned threads) {
  for_each_sample(trajectory.size(), threads, [&](std::size_t i) {
    TrajectorySample& s = trajectory[i];
    s.torque = inverse_dynamics(model, s.q, s.qd, s.qdd);
  });
}

GaitColumns gait_columns(const FiveLinkModel& model, const Trajectory& trajectory,
                         unsigned threads) {
  const std::size_t n = trajectory.size();
  const std::vector<double> column(n);
  GaitColumns c{column, column, column, column, column, column, column};
  for_each_sample(n, threads, [&](std::size_t i) {
    const TrajectorySample& s = trajectory[i];
    const GaitMeasures m = gait_measures(model, s.q);
    c.X1[i] = m.X1;
    c.X2[i] = m.X2;
    c.Y1[i] = m.Y1;
    c.toe_height[i] = m.toe_height;
    const FootLoad load = stance_foot_load(model, link_trig(s.q), s.qd, s.qdd, s.torque(kLink1));
    c.ground_force_x[i] = load.force.x();
    c.ground_force_y[i] = load.force.y();
    c.centre_of_pressure[i] = load.force.y() != 0 ? load.centre_of_pressure() : 0.0;
  });
  return c;
}

}  // namespace gaitlab
