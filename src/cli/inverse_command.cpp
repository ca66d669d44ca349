// gaitlab inverse: joint torques of a kinematics file by inverse dynamics.
#include <cmath>
#include <cstdio>
#include <string>

#include "cli/command.hpp"
#include "io/trajectory_csv.hpp"
#include "trajectory/trajectory.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  po::options_description o("gaitlab inverse: joint torques from kinematics");
  o.add_options()("in", po::value<std::string>()->required()->value_name("KIN.csv"),
                  "kinematics file: columns t, th*, thd*, thdd* of the trajectory schema, "
                  "read by header name")(
      "out", po::value<std::string>()->required()->value_name("OUT.csv"),
      "output: the full trajectory schema with T1..T6, then X1, X2, Y1");
  o.add(model_options());
  return o;
}

int run(const po::variables_map& vm, const Context& context) {
  const FiveLinkModel model = model_from(vm, context);
  const std::string in = vm["in"].as<std::string>();
  const std::string out = vm["out"].as<std::string>();

  const Trajectory trajectory = with_inverse_dynamics_torques(model, read_kinematics_csv(in));
  GaitColumns gait = gait_columns(model, trajectory);
  write_trajectory_csv(
      out, trajectory,
      {{"X1", std::move(gait.X1)}, {"X2", std::move(gait.X2)}, {"Y1", std::move(gait.Y1)}});

  std::printf("inverse: %zu samples, t = %g .. %g s\n", trajectory.size(), trajectory.front().t,
              trajectory.back().t);
  std::printf("  peak |T| (N m):");
  for (Eigen::Index j = 0; j < 5; ++j) {
    std::size_t at = 0;
    for (std::size_t i = 1; i < trajectory.size(); ++i) {
      if (std::abs(trajectory[i].torque(j)) > std::abs(trajectory[at].torque(j))) at = i;
    }
    std::printf("  T%d %.1f at %.3g s", kLinkNumber[j], std::abs(trajectory[at].torque(j)),
                trajectory[at].t);
  }
  std::printf("\n  wrote %s\n", out.c_str());
  return kExitOk;
}

}  // namespace

Command inverse_command() {
  return {"inverse", "joint torques of a kinematics CSV by inverse dynamics", options, run};
}

}  // namespace gaitlab::cli
