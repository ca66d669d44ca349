#include "results/study_directory.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <system_error>

#include "io/json_file.hpp"
#include "results/first_step_files.hpp"
#include "results/sensitivity_files.hpp"
#include "results/study_json.hpp"
#include "results/summary_csv.hpp"
#include "results/trials_csv.hpp"

namespace gaitlab {
namespace {

// What trials.csv and deviation_curves.csv will take, from above: a trial
// row is under 600 bytes (45 cells, most of them empty or shortest-round-
// trip numbers of at most 24 characters, and a message), a curve value
// under 25 bytes with its comma.
std::uintmax_t study_file_bytes(const StudyDefinition& study, const Shard& shard) {
  std::uintmax_t bytes = 0;
  for (std::size_t a = 0; a < study.arms.size(); ++a) {
    std::uintmax_t per_trial = 600;
    if (study.arms[a].side == StudySide::direct) {
      per_trial += 64 + 25 * static_cast<std::uintmax_t>(std::max(0, study.replay.output_points));
    }
    bytes += shard_trials_of_arm(study, shard, a) * per_trial;
  }
  return bytes;
}

// Memory no longer bounds a study; the disk does: refuse at once what would
// fill it rather than fail after hours.
void require_disk_space(const std::filesystem::path& out, const StudyDefinition& study,
                        const Shard& shard) {
  std::error_code ec;
  const std::filesystem::space_info space = std::filesystem::space(out, ec);
  const std::uintmax_t bytes = study_file_bytes(study, shard);
  if (!ec && bytes > space.available) {
    throw std::invalid_argument(
        "study: " + std::to_string(study.arms.size()) + " arms x " +
        std::to_string(study.levels.size()) + " levels x " + std::to_string(study.trials) +
        " trials in " + std::to_string(shard.count) + " part(s) would write ~" +
        std::to_string(bytes >> 20) + " MiB per part, more than the " +
        std::to_string(space.available >> 20) + " MiB free on the disk of " + out.string() +
        ": fewer trials or output points, or --shard I/N with the parts on other disks");
  }
}

// Whether any trial of this shard runs a loop (the trials.csv columns).
bool shard_has_loops(const StudyDefinition& study, const Shard& shard) {
  for (std::size_t a = 0; a < study.arms.size(); ++a) {
    const StudyArm& arm = study.arms[a];
    const bool loop = arm.side == StudySide::direct &&
                      (arm.direct.feedback.active() || study.replay.feedback.active());
    if (loop && shard_trials_of_arm(study, shard, a) > 0) return true;
  }
  return false;
}

}  // namespace

StudyOutcome write_study_directory(const std::filesystem::path& out, ResultRecord record,
                                   const StudyContext& context, const RunSettings& run,
                                   const StudyProducer& produce) {
  const StudyDefinition& study = context.study();
  require_disk_space(out, study, run.shard);
  StudyOutcome outcome;
  write_trial_files(out, shard_has_loops(study, run.shard), study.replay.output_points,
                    [&](const StudyRecordSink& sink) { outcome = produce(sink); });
  if (study.linear) write_prediction_csv(out / "linear.csv", outcome.predictions);
  write_summary_csv(out / "summary.csv", outcome.summary);
  write_json_file(out / "study.json", study_result_json(std::move(record), context, run, outcome));
  return outcome;
}

PlanFile write_study_plan(const std::filesystem::path& out, ResultRecord record,
                          const SolvedStudyPlan& plan) {
  record.command = "study (plan)";
  write_first_step_result(out / "plan", record, plan.problem, plan.solution, plan.analysis,
                          plan.solver, plan.starts, plan.seconds);
  return read_plan_file(out / "plan");
}

}  // namespace gaitlab
