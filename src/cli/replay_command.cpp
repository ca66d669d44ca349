// gaitlab replay: an optimized plan's torques drive the model open-loop.
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "cli/first_step_options.hpp"
#include "cli/integrator_options.hpp"
#include "integrators/replay.hpp"
#include "io/plan_file.hpp"
#include "io/simulation_files.hpp"
#include "io/trajectory_csv.hpp"
#include "version.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  const ReplaySettings d;
  po::options_description o("gaitlab replay: a plan's torques drive the model open-loop");
  o.add_options()("plan", po::value<std::string>()->required()->value_name("DIR"),
                  "output directory of gaitlab optimize (its summary.json)")(
      "input", po::value<std::string>()->default_value(replay_input_name(d.input)),
      "exact (the plan's inverse dynamics at every step) or sampled")(
      "fs", number_with_default(d.sample_rate), "Hz, sampling rate of sampled torques")(
      "interp", po::value<std::string>()->default_value(interpolation_name(d.interpolation)),
      "sampled torques between samples: zoh, linear, cubic")(
      "points", po::value<int>()->default_value(d.output_points), "output samples over [0, tf]")(
      "out", po::value<std::string>()->value_name("DIR"),
      "output directory (default: PLAN/replay)");
  o.add(integrator_options()).add(event_options());
  return o;
}

int run(const po::variables_map& vm, const Context&) {
  const std::filesystem::path plan_dir = vm["plan"].as<std::string>();
  const std::filesystem::path out =
      vm.count("out") ? std::filesystem::path(vm["out"].as<std::string>()) : plan_dir / "replay";
  const PlanFile plan = read_plan_file(plan_dir);
  const FiveLinkModel model(plan.model);
  ReplaySettings s;
  s.input = parse_replay_input(vm["input"].as<std::string>());
  s.sample_rate = vm["fs"].as<double>();
  s.interpolation = parse_interpolation(vm["interp"].as<std::string>());
  s.output_points = vm["points"].as<int>();
  if (s.output_points < 2) throw std::invalid_argument("--points must be at least 2");
  s.integrator = integrator_settings_from(vm);
  s.events = event_settings_from(vm);

  const ReplayResult r = replay(model, plan.plan, s);
  // The numbers beside the result: the same run at 100x tighter tolerances
  // (its integration error), and the exact-input floor.
  ReplaySettings tight = s;
  tight.integrator = tightened(s.integrator, 100);
  const double integration_error = angle_difference(r, replay(model, plan.plan, tight));
  const NumericalFloor floor = numerical_floor(model, plan.plan, s, 100);
  GaitColumns gait = gait_columns(model, r.simulation.trajectory);
  write_trajectory_csv(out / "replay.csv", r.simulation.trajectory,
                       {{"X1", std::move(gait.X1)},
                        {"X2", std::move(gait.X2)},
                        {"Y1", std::move(gait.Y1)},
                        {"Ytoe", std::move(gait.toe_height)}});
  write_deviation_csv(out / "deviation.csv", r.deviation);
  write_events_csv(out / "events.csv", r.simulation.events);
  Json summary = {{"gaitlab_version", kVersion},
                  {"command", "replay"},
                  {"config", options_json(vm)},
                  {"plan", (plan_dir / "summary.json").string()},
                  {"plan_tf", plan.plan.duration()}};
  summary.update(replay_json(r, s));
  summary["numerical_floor"] = numerical_floor_json(floor, s.integrator);
  summary["numerical_floor"]["this_run_vs_tightened_deg"] =
      integration_error * 180 / std::numbers::pi;
  write_json_file(out / "replay.json", summary);

  constexpr double deg = 180 / std::numbers::pi;
  const IntegratorStats& st = r.simulation.stats;
  std::printf("replay: %s input, %s rtol %g: %s at t = %.4g of %.4g s\n",
              replay_input_name(s.input).c_str(), integrator_label(s.integrator).c_str(),
              s.integrator.rtol, simulation_status_name(r.simulation.status).c_str(),
              r.simulation.trajectory.back().t, plan.plan.duration());
  if (!r.simulation.message.empty()) std::printf("  %s\n", r.simulation.message.c_str());
  std::printf("  %ld steps, %ld RHS, %ld Jacobians, %.3g ms\n", st.steps, st.rhs_evaluations,
              st.jacobian_evaluations, r.simulation.seconds * 1e3);
  std::printf("  deviation from the plan: max %.3g deg, at the end %.3g deg; first above",
              r.max_angle_deviation * deg, r.final_angle_deviation * deg);
  for (std::size_t k = 0; k < kDeviationThresholdsDeg.size(); ++k) {
    if (r.first_exceeds[k]) {
      std::printf(" %g deg at %.3g s;", kDeviationThresholdsDeg[k], *r.first_exceeds[k]);
    } else {
      std::printf(" %g deg never;", kDeviationThresholdsDeg[k]);
    }
  }
  std::printf("\n");
  std::printf(
      "  numerical floor: exact-input replay ends %.2g deg off at these settings, %.2g deg at "
      "rtol/100; this run against rtol/100: %.2g deg\n",
      floor.final_deviation * deg, floor.tight_final_deviation * deg, integration_error * deg);
  for (const Event& e : r.simulation.events) {
    std::printf("  event %s at t = %.4f s\n", event_name(e.kind).c_str(), e.t);
  }
  std::printf("  wrote %s/{replay.csv, deviation.csv, events.csv, replay.json}\n", out.c_str());
  return kExitOk;
}

}  // namespace

Command replay_command() {
  return {"replay", "open-loop direct-dynamics replay of an optimized plan", options, run};
}

}  // namespace gaitlab::cli
