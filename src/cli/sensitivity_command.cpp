// gaitlab sensitivity: the linearisation of a plan's replay (docs/sensitivity.md).
#include <cstdio>
#include <filesystem>

#include "cli/command.hpp"
#include "io/plan_file.hpp"
#include "io/result_directory.hpp"
#include "model/units.hpp"
#include "options/integrator_options.hpp"
#include "options/linear_options.hpp"
#include "options/study_file.hpp"
#include "results/sensitivity_files.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  po::options_description o(
      "gaitlab sensitivity: Phi(t, 0), Lyapunov exponent, parameter sensitivities and the "
      "linear prediction of a study along a plan's replay");
  o.add_options()("plan", po::value<std::string>()->required()->value_name("DIR"),
                  "output directory of gaitlab optimize (its summary.json)")(
      "study", po::value<std::string>()->value_name("FILE"),
      "a study file: its replay settings replace these, and each direct arm gets the linear "
      "prediction at each level")("out", po::value<std::string>()->value_name("DIR"),
                                  "output directory (default: PLAN/sensitivity)");
  o.add(replay_options(ReplaySettings{}, "Hz, sampling rate of sampled torques"));
  o.add(linear_options());
  return o;
}

int run(const po::variables_map& vm, const Context& context) {
  const std::filesystem::path plan_dir = vm["plan"].as<std::string>();
  const std::filesystem::path out = vm.count("out")
                                        ? std::filesystem::path(vm["out"].as<std::string>())
                                        : plan_dir / "sensitivity";
  std::vector<InputPath> reads{{"plan", plan_dir}};
  if (vm.count("study")) reads.push_back({"study_file", vm["study"].as<std::string>()});
  ResultDirectory set(out, context.reads(reads));
  const PlanFile plan = read_plan_file(plan_dir);
  const FiveLinkModel model(plan.model);
  const LinearSettings linear = linear_settings_from(vm);
  ReplaySettings replay = replay_settings_from(vm);
  std::vector<InputFile> inputs{input_file("plan", plan.file)};
  std::optional<StudyFile> study;
  if (vm.count("study")) {
    const std::filesystem::path file = vm["study"].as<std::string>();
    study = load_study_file(file, StudyOverrides{std::nullopt, plan_dir});
    replay = study->study.replay;
    inputs.push_back(input_file("study_file", file));
  }

  const SensitivityReport report = sensitivity_report(model, plan.plan, replay, linear);
  std::vector<ArmPrediction> predictions;
  if (study) {
    const StudyContext trials(model, plan.plan, study->study, plan.continuation);
    predictions = predict_direct_arms(trials, linear);
  }
  write_sensitivity_result(set.path(), context.record("sensitivity", linear.seed, inputs), report,
                           replay, linear, predictions);
  set.commit();

  const std::size_t last = report.run.t.size() - 1;
  std::printf(
      "sensitivity: %zu sensitivities along the %s replay to t = %.4g s, %ld steps, %.3g ms\n",
      10 + report.run.parameters.size(), replay_input_name(replay.input).c_str(),
      report.run.t[last], report.run.stats.steps, report.run.seconds * 1e3);
  std::printf(
      "  amplification sigma_1(Phi) = %.3g at the end, Lyapunov exponent %.3g /s (e-fold in %.3g "
      "s)\n",
      report.singular_values[last][0], report.ftle[last], 1 / report.ftle[last]);
  std::printf("  leading parameters at the end (deg per 1 %%):");
  for (std::size_t k = 0; k < 3 && k < report.effects.size(); ++k) {
    const ParameterEffect& e = report.effects[k];
    std::printf(" %s %.3g (th%d);", e.parameter.c_str(), e.largest, kLinkNumber[e.joint]);
  }
  std::printf("\n");
  for (const ArmPrediction& a : predictions) {
    std::printf("  %s (%.3g ms):", a.arm.c_str(), a.response.seconds * 1e3);
    for (const DeviationPrediction& p : a.levels) {
      if (p.median_time_to_1deg) {
        std::printf(" level %g: 1 deg at %.3g s;", p.level, *p.median_time_to_1deg);
      } else {
        std::printf(" level %g: 1 deg by %.0f %% of draws;", p.level, 100 * p.rate_exceeds_1deg);
      }
    }
    std::printf("\n");
  }
  std::printf("  wrote %s/{singular_values.csv, parameters.csv%s, sensitivity.json}\n", out.c_str(),
              predictions.empty() ? "" : ", prediction.csv");
  return kExitOk;
}

}  // namespace

Command sensitivity_command() {
  return {"sensitivity",
          "linear sensitivity of a plan's replay and the linear prediction of a study", options,
          run};
}

}  // namespace gaitlab::cli
