// gaitlab inverse: joint torques of a kinematics file by inverse dynamics.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "cli/command.hpp"
#include "cli/differentiation_options.hpp"
#include "io/trajectory_csv.hpp"
#include "signal/differentiation.hpp"
#include "trajectory/trajectory.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  po::options_description o("gaitlab inverse: joint torques from kinematics");
  o.add_options()("in", po::value<std::string>()->required()->value_name("KIN.csv"),
                  "kinematics file: columns t, th*, thd*, thdd* of the trajectory schema, "
                  "read by header name (only t, th* with --differentiate)")(
      "out", po::value<std::string>()->required()->value_name("OUT.csv"),
      "output: the full trajectory schema with T1..T6, then X1, X2, Y1, Ytoe (th* are the "
      "smoothed angles when differentiating)")(
      "noise-deg", number_with_default(0),
      "spline-criterion variance: the angles' noise standard deviation, deg");
  o.add(differentiation_options("none", true)).add(model_options());
  return o;
}

// Kinematics from angles alone: each joint differentiated on the file's
// uniform clock.
Kinematics differentiated(const AngleTable& angles, const po::variables_map& vm,
                          const std::string& file) {
  const std::size_t n = angles.t.size();
  if (n < 4) throw std::runtime_error(file + ": differentiation needs at least 4 samples");
  const double h = (angles.t.back() - angles.t.front()) / (n - 1);
  for (std::size_t i = 1; i < n; ++i) {
    if (std::abs(angles.t[i] - angles.t[i - 1] - h) > 1e-6 * h) {
      throw std::runtime_error(file + ": data row " + std::to_string(i + 1) +
                               ": times are not uniformly spaced, which differentiation needs");
    }
  }
  const DifferentiationChoice choice = differentiation_from(vm);
  const double noise = vm["noise-deg"].as<double>() * std::numbers::pi / 180;
  if (!(noise >= 0) || !std::isfinite(noise)) {
    throw std::invalid_argument("--noise-deg must be finite and not negative");
  }
  const Differentiator differentiate(static_cast<int>(n), h, *choice.method, choice.settings);
  Kinematics k(n);
  for (std::size_t i = 0; i < n; ++i) k[i].t = angles.t[i];
  for (Eigen::Index j = 0; j < 5; ++j) {
    std::vector<double> x(n);
    for (std::size_t i = 0; i < n; ++i) x[i] = angles.q[i](j);
    const Derivatives d = differentiate(x, noise * noise);
    for (std::size_t i = 0; i < n; ++i) {
      k[i].q(j) = d.value[i];
      k[i].qd(j) = d.rate[i];
      k[i].qdd(j) = d.acceleration[i];
    }
  }
  return k;
}

int run(const po::variables_map& vm, const Context& context) {
  const FiveLinkModel model = model_from(vm, context);
  const std::string in = vm["in"].as<std::string>();
  const std::string out = vm["out"].as<std::string>();

  const bool estimate = vm["differentiate"].as<std::string>() != "none";
  const Trajectory trajectory = with_inverse_dynamics_torques(
      model, estimate ? differentiated(read_angles_csv(in), vm, in) : read_kinematics_csv(in));
  GaitColumns gait = gait_columns(model, trajectory);
  write_trajectory_csv(out, trajectory,
                       {{"X1", std::move(gait.X1)},
                        {"X2", std::move(gait.X2)},
                        {"Y1", std::move(gait.Y1)},
                        {"Ytoe", std::move(gait.toe_height)}});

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
