// gaitlab gain-scan: how much feedback the direct approach needs (docs/feedback.md).
#include <cstdio>
#include <filesystem>

#include "cli/command.hpp"
#include "cli/study_inputs.hpp"
#include "io/result_directory.hpp"
#include "options/study_file.hpp"
#include "results/gain_scan_files.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  return study_file_options(
      "gaitlab gain-scan FILE: the violation rate against the feedback's omega per perturbation, "
      "level and delay, and the window of omega that holds the step (docs/feedback.md)",
      "a study file with a [scan] section", "trials per point (overrides the file)");
}

int run(const po::variables_map& vm, const Context& context) {
  const StudyRun inputs = study_run_from(vm);
  const std::filesystem::path& out = inputs.out;
  RunSettings run;
  run.threads = threads_from(vm, "threads");
  const GainScanFile definition = load_gain_scan_file(inputs.file, inputs.overrides);
  const StudyDefinition& study = definition.study.study;
  ResultRecord record =
      context.record("gain-scan", study.seed, {input_file("scan_file", inputs.file)});
  std::vector<InputPath> reads{{"scan_file", inputs.file}};
  if (definition.study.plan.directory) reads.push_back({"plan", *definition.study.plan.directory});
  ResultDirectory set(out, context.reads(reads));
  const PlanFile plan = resolve_study_plan(definition.study.plan, set, record);
  const GainScanResult result =
      run_gain_scan(FiveLinkModel(plan.model), plan.plan, study, definition.scan, run);
  write_gain_scan_result(set.path(), record, study, definition.scan, result);
  set.commit();

  std::printf("gain-scan %s: %s, %zu points, %zu trials in %.2f s\n", study.name.c_str(),
              feedback_law_name(definition.scan.feedback.law).c_str(), result.points.size(),
              result.trials_run, result.seconds);
  for (const GainWindow& w : result.windows) {
    std::printf("  %-16s level %-6g delay %-5g s: ", w.arm.c_str(), w.level, w.delay);
    if (!w.least_omega) {
      std::printf("no omega of the grid holds the rate at %g\n", definition.scan.target_rate);
      continue;
    }
    std::printf("omega from %.3g", *w.least_omega);
    if (w.least_bracket) std::printf(" (fails at %.3g)", *w.least_bracket);
    if (w.greatest_omega) {
      std::printf(" to %.3g rad/s (fails again at %.3g)", *w.greatest_omega, *w.greatest_bracket);
    } else {
      std::printf(" rad/s up to the grid's end");
    }
    if (w.share_at_least) std::printf(", feedback %.2g of the torque", *w.share_at_least);
    std::printf("\n");
  }
  std::printf("  wrote %s/{scan.csv, window.csv, scan.json}\n", out.c_str());
  return kExitOk;
}

}  // namespace

Command gain_scan_command() {
  return {"gain-scan", "how much feedback the direct approach needs: violation rate against omega",
          options, run, "file"};
}

}  // namespace gaitlab::cli
