// gaitlab inverse: joint torques of a kinematics file by inverse dynamics.
#include <cmath>
#include <cstdio>
#include <future>
#include <string>

#include "cli/command.hpp"
#include "cli/heap_for_tables.hpp"
#include "io/file_error.hpp"
#include "io/opensim_files.hpp"
#include "io/result_directory.hpp"
#include "io/trajectory_csv.hpp"
#include "model/units.hpp"
#include "options/differentiation_options.hpp"
#include "results/inverse_files.hpp"
#include "results/simulation_files.hpp"
#include "trajectory/trajectory.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  po::options_description o("gaitlab inverse: joint torques from kinematics");
  o.add_options()(
      "in", po::value<std::string>()->required()->value_name("KIN.csv"),
      "kinematics file: columns t, th*, thd*, thdd* of the trajectory schema, "
      "read by header name (only t, th* with --differentiate); or an OpenSim .mot or .sto "
      "of the joint-angle coordinates (docs/opensim.md), with --differentiate")(
      "format", po::value<std::string>()->default_value("auto"),
      "the kinematics file's format: auto (by extension: .mot and .sto are OpenSim's), csv, "
      "opensim")(
      "out", po::value<std::string>()->required()->value_name("OUT.csv"),
      "output: the full trajectory schema with T1..T6, then X1, X2, Y1, Ytoe (th* are the "
      "smoothed angles when differentiating); OUT with .json gets the record")(
      "noise-deg", number_with_default(0),
      "spline-criterion variance: the angles' noise standard deviation, deg")(
      "threads", threads_with_default(0),
      "threads that read, differentiate, compute and write (0: all cores); the output does not "
      "depend on them");
  o.add(differentiation_options("none", true)).add(model_options());
  return o;
}

// The kinematics from angles alone, each joint differentiated on the
// file's uniform clock, as a trajectory whose torques are set next.
Trajectory differentiated(const AngleTable& angles, const DifferentiationChoice& choice,
                          double noise, const std::string& file, unsigned threads) {
  const std::size_t n = angles.t.size();
  if (n < 4) throw FileError(file + ": differentiation needs at least 4 samples");
  const double h = (angles.t.back() - angles.t.front()) / (n - 1);
  for (std::size_t i = 1; i < n; ++i) {
    if (std::abs(angles.t[i] - angles.t[i - 1] - h) > 1e-6 * h) {
      throw FileError(file + ": data row " + std::to_string(i + 1) +
                      ": times are not uniformly spaced, which differentiation needs");
    }
  }
  const Differentiator differentiate(static_cast<int>(n), h, *choice.method, choice.settings);
  const AngleDerivatives d = differentiate_angles(differentiate, angles.q, noise * noise, threads);
  Trajectory motion;
  motion.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    motion.push_back({{angles.t[i], d.q[i], d.qd[i], d.qdd[i]}, Vector5::Zero()});
  }
  return motion;
}

int run(const po::variables_map& vm, const Context& context) {
  const ModelSource source = model_from(vm, context);
  const std::string in = vm["in"].as<std::string>();
  const std::filesystem::path out = vm["out"].as<std::string>();
  const DifferentiationChoice choice = differentiation_from(vm);
  const double noise = radians(vm["noise-deg"].as<double>());
  const unsigned threads = threads_from(vm, "threads");
  require(noise >= 0 && std::isfinite(noise), "noise-deg", "must be finite and not negative");
  ResultFiles files(context.reads({{"kinematics", in}}, source.inputs));  // whole, the record last
  const auto trajectory_file = files.add(out), record_file = files.add(record_path_of(out));
  prepare_heap_for_tables();  // before the first table and the threads

  const InputFormat format =
      for_option("format", [&] { return input_format_of(in, vm["format"].as<std::string>()); });
  // An OpenSim motion holds angles only: their rates come from differentiation.
  if (format == InputFormat::opensim && !choice.method) {
    throw OptionError("differentiate",
                      "--differentiate: an OpenSim motion holds angles only; choose a method "
                      "(e.g. --differentiate spline)");
  }
  // The input's hash for the record, beside the work on its content (after
  // it, on one thread).
  std::future<InputFile> hashed =
      std::async(threads == 1 ? std::launch::deferred : std::launch::async,
                 [&] { return input_file("kinematics", in); });
  const auto angles = [&] {
    return format == InputFormat::opensim ? read_opensim_angles(in) : read_angles_csv(in, threads);
  };
  Trajectory trajectory;
  if (choice.method) {
    trajectory = differentiated(angles(), choice, noise, in, threads);
    set_inverse_dynamics_torques(source.model, trajectory, threads);
  } else {
    trajectory =
        with_inverse_dynamics_torques(source.model, read_kinematics_csv(in, threads), threads);
  }
  std::vector<InputFile> inputs = source.inputs;
  inputs.push_back(hashed.get());
  const Json settings = {
      {"differentiation", choice.method
                              ? differentiation_settings_json(*choice.method, choice.settings)
                              : Json("none (the file's rates and accelerations)")},
      {"noise_deg", noise * kDegPerRad}};
  write_inverse_result(trajectory_file, record_file, out, context.record("inverse", {}, inputs),
                       source.model, trajectory, settings, threads);
  files.commit();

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
