// gaitlab replay: an optimized plan's torques drive the model open-loop.
#include <cstdio>
#include <filesystem>

#include "cli/command.hpp"
#include "integrators/replay.hpp"
#include "io/plan_file.hpp"
#include "io/result_directory.hpp"
#include "model/units.hpp"
#include "options/feedback_options.hpp"
#include "options/integrator_options.hpp"
#include "results/simulation_files.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  po::options_description o(
      "gaitlab replay: a plan's torques drive the model, open loop or with feedback");
  o.add_options()("plan", po::value<std::string>()->required()->value_name("DIR"),
                  "output directory of gaitlab optimize (its summary.json)")(
      "out", po::value<std::string>()->value_name("DIR"),
      "output directory (default: PLAN/replay)");
  o.add(replay_options(ReplaySettings{}, "Hz, sampling rate of sampled torques"));
  o.add(feedback_options());
  return o;
}

void print_summary(const ReplayResult& r, const ReplaySettings& s, double tf,
                   const NumericalFloor& floor, double integration_error) {
  const IntegratorStats& st = r.simulation.stats;
  std::printf("replay: %s input, %s rtol %g: %s at t = %.4g of %.4g s\n",
              replay_input_name(s.input).c_str(), integrator_label(s.integrator).c_str(),
              s.integrator.rtol, simulation_status_name(r.simulation.status).c_str(),
              r.simulation.trajectory.back().t, tf);
  if (!r.simulation.message.empty()) std::printf("  %s\n", r.simulation.message.c_str());
  std::printf("  %ld steps, %ld RHS, %ld Jacobians, %.3g ms\n", st.steps, st.rhs_evaluations,
              st.jacobian_evaluations, r.simulation.seconds * 1e3);
  std::printf("  deviation from the plan: max %.3g deg, at the end %.3g deg; first above",
              r.max_angle_deviation * kDegPerRad, r.final_angle_deviation * kDegPerRad);
  for (std::size_t k = 0; k < kDeviationThresholdsDeg.size(); ++k) {
    if (r.first_exceeds[k]) {
      std::printf(" %g deg at %.3g s;", kDeviationThresholdsDeg[k], *r.first_exceeds[k]);
    } else {
      std::printf(" %g deg never;", kDeviationThresholdsDeg[k]);
    }
  }
  std::printf(
      "\n  numerical floor: exact-input replay ends %.2g deg off at these settings, %.2g deg at "
      "rtol/100; this run against rtol/100: %.2g deg\n",
      floor.final_deviation * kDegPerRad, floor.tight_final_deviation * kDegPerRad,
      integration_error * kDegPerRad);
  if (r.feedback) {
    const FeedbackSettings& f = s.feedback;
    std::printf(
        "  feedback %s, omega %g rad/s, zeta %g, delay %g s: %.3g of the plan's torque "
        "(RMS), peak %.3g N m%s\n",
        feedback_law_name(f.law).c_str(), f.omega, f.zeta, f.delay, r.feedback->torque_share,
        r.feedback->peak_feedback, r.feedback->saturated() ? ", at the torque limit" : "");
  }
  for (const Event& e : r.simulation.events) {
    std::printf("  event %s at t = %.4f s\n", event_name(e.kind).c_str(), e.t);
  }
}

int run(const po::variables_map& vm, const Context& context) {
  const std::filesystem::path plan_dir = vm["plan"].as<std::string>();
  const std::filesystem::path out =
      vm.count("out") ? std::filesystem::path(vm["out"].as<std::string>()) : plan_dir / "replay";
  ReplaySettings s = replay_settings_from(vm);
  s.feedback = feedback_settings_from(vm);
  ResultDirectory set(out, context.reads({{"plan", plan_dir}}));
  const PlanFile plan = read_plan_file(plan_dir);
  const FiveLinkModel model(plan.model);

  const ReplayResult r = replay(model, plan.plan, s);
  // The numbers beside the result: the same run at 100x tighter tolerances
  // (its integration error), and the exact-input floor.
  ReplaySettings tight = s;
  tight.integrator = tightened(s.integrator, 100);
  const double integration_error = angle_difference(r, replay(model, plan.plan, tight));
  const NumericalFloor floor = numerical_floor(model, plan.plan, s, 100);
  write_replay_result(set.path(), context.record("replay", {}, {input_file("plan", plan.file)}),
                      model, r, s, plan.plan.duration(), floor, integration_error);
  set.commit();

  print_summary(r, s, plan.plan.duration(), floor, integration_error);
  std::printf("  wrote %s/{replay.csv, deviation.csv, events.csv, replay.json}\n", out.c_str());
  return kExitOk;
}

}  // namespace

Command replay_command() {
  return {"replay", "direct-dynamics replay of an optimized plan, open loop or with feedback",
          options, run};
}

}  // namespace gaitlab::cli
