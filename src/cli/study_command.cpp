// gaitlab study: a sensitivity study described by an INI file (docs/studies.md).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>

#include "cli/command.hpp"
#include "cli/study_inputs.hpp"
#include "experiments/study_run.hpp"
#include "io/result_directory.hpp"
#include "options/study_file.hpp"
#include "results/study_directory.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  po::options_description o =
      study_file_options("gaitlab study FILE: a sensitivity study (docs/studies.md)",
                         "the study's INI file", "trials per arm and level (overrides the file)");
  o.add_options()("shard", po::value<std::string>()->default_value("0/1"),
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
  const StudyRun inputs = study_run_from(vm);
  const std::filesystem::path& file = inputs.file;
  const std::filesystem::path& out = inputs.out;
  RunSettings run;
  run.threads = threads_from(vm, "threads");
  run.shard = as_option_error("shard", [&] { return parse_shard(vm["shard"].as<std::string>()); });
  Progress progress;
  run.progress = [&](std::size_t done, std::size_t total) { progress(done, total); };

  const StudyFile definition = load_study_file(file, inputs.overrides);
  const StudyDefinition& study = definition.study;
  ResultRecord record = context.record("study", study.seed, {input_file("study_file", file)});
  std::vector<InputPath> reads{{"study_file", file}};
  if (definition.plan.directory) reads.push_back({"plan", *definition.plan.directory});
  ResultDirectory set(out, context.reads(reads));
  const PlanFile plan = resolve_study_plan(definition.plan, set, record);

  const StudyContext context_of_trials(FiveLinkModel(plan.model), plan.plan, study,
                                       plan.continuation);
  // The trials stream into the files as they finish (memory does not grow
  // with their number).
  const StudyOutcome ran = write_study_directory(
      set.path(), record, context_of_trials, run,
      [&](const StudyRecordSink& sink) { return run_study(context_of_trials, run, sink); });
  set.commit();

  std::printf("study %s: %zu trials (%zu arms x %zu levels x %d, shard %d/%d) in %.2f s, %.0f/s\n",
              study.name.c_str(), ran.trials, study.arms.size(), study.levels.size(), study.trials,
              run.shard.index, run.shard.count, ran.seconds,
              ran.trials / std::max(ran.seconds, 1e-9));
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
