// gaitlab study: a sensitivity study described by an INI file (docs/studies.md).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>

#include "cli/command.hpp"
#include "experiments/study_file.hpp"
#include "io/result_directory.hpp"
#include "results/study_files.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  po::options_description o("gaitlab study FILE: a sensitivity study (docs/studies.md)");
  o.add_options()("file", po::value<std::string>()->required()->value_name("FILE"),
                  "the study's INI file")(
      "out", po::value<std::string>(), "output directory (default: results/ and the file's stem)")(
      "plan", po::value<std::string>()->value_name("DIR"),
      "the plan's directory (overrides the file's plan or speed)")(
      "trials", po::value<int>(), "trials per arm and level (overrides the file)")(
      "threads", threads_with_default(0), "threads (0: all cores)")(
      "shard", po::value<std::string>()->default_value("0/1"),
      "I/N: run the trials whose index % N == I (merge the parts with gaitlab merge)");
  return o;
}

// A progress line on stderr when it is a terminal, at most ten times a second.
class Progress {
 public:
  Progress() : enabled_(::isatty(STDERR_FILENO) == 1), began_(std::chrono::steady_clock::now()) {}
  void operator()(std::size_t done, std::size_t total) {
    if (!enabled_) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - began_).count();
    const double rate = done / std::max(elapsed, 1e-9);
    const int width = 30, filled = static_cast<int>(width * done / std::max<std::size_t>(total, 1));
    std::fprintf(stderr, "\r[%s%s] %zu/%zu trials, %.0f/s, %.1f s left ",
                 std::string(filled, '=').c_str(), std::string(width - filled, ' ').c_str(), done,
                 total, rate, (total - done) / std::max(rate, 1e-9));
    if (done == total) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point began_, last_{};
  std::mutex mutex_;
};

int run(const po::variables_map& vm, const Context& context) {
  const std::filesystem::path file = vm["file"].as<std::string>();
  const std::filesystem::path out = vm.count("out")
                                        ? std::filesystem::path(vm["out"].as<std::string>())
                                        : std::filesystem::path("results") / file.stem();
  StudyOverrides overrides;
  if (vm.count("trials")) {
    overrides.trials = vm["trials"].as<int>();
    require(*overrides.trials >= 1, "trials", "must be at least 1");
  }
  if (vm.count("plan")) overrides.plan = vm["plan"].as<std::string>();
  RunSettings run;
  run.threads = threads_from(vm, "threads");
  run.shard = as_option_error("shard", [&] { return parse_shard(vm["shard"].as<std::string>()); });
  Progress progress;
  run.progress = [&](std::size_t done, std::size_t total) { progress(done, total); };

  const StudyFile definition = load_study_file(file, overrides);
  const StudyDefinition& study = definition.study;
  ResultRecord record = context.record("study", study.seed, {input_file("study_file", file)});
  ResultDirectory set(out);
  const PlanFile plan = study_plan(definition.plan, set.path(), record);
  InputFile plan_input = input_file("plan", plan.file);
  if (!definition.plan.directory) plan_input.path = set.final_path_of(plan.file).string();
  record.inputs.push_back(plan_input);

  const auto began = std::chrono::steady_clock::now();
  const StudyContext context_of_trials(FiveLinkModel(plan.model), plan.plan, study,
                                       plan.continuation);
  const std::vector<TrialRecord> records = run_trials(context_of_trials, run);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  write_study_result(set.path(), record, context_of_trials, records, run, seconds);
  set.commit();

  std::printf("study %s: %zu trials (%zu arms x %zu levels x %d, shard %d/%d) in %.2f s, %.0f/s\n",
              study.name.c_str(), records.size(), study.arms.size(), study.levels.size(),
              study.trials, run.shard.index, run.shard.count, seconds,
              records.size() / std::max(seconds, 1e-9));
  std::printf("  wrote %s/{trials.csv, deviation_curves.csv, summary.csv, study.json}\n",
              out.c_str());
  return kExitOk;
}

}  // namespace

Command study_command() {
  return {"study", "a sensitivity study: Monte Carlo over perturbed torques, models, kinematics",
          options, run, "file"};
}

}  // namespace gaitlab::cli
