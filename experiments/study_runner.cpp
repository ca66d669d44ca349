#include "experiments/study_runner.hpp"

#include <algorithm>
#include <stdexcept>
#include <tuple>

#include "parallel/ordered_parallel_for.hpp"

namespace gaitlab {

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("index");
    s.count = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("count");
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard: '" + text + "' is not I/N");
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count) {
    throw std::invalid_argument("--shard: need 0 <= I < N, got " + text);
  }
  return s;
}

std::size_t shard_trials_of_arm(const StudyDefinition& study, const Shard& shard, std::size_t arm) {
  const std::size_t per_arm = study.levels.size() * static_cast<std::size_t>(study.trials);
  const auto count = static_cast<std::size_t>(shard.count);
  const std::size_t first = arm * per_arm;
  // The arm's first global index that is the shard's index mod count.
  const std::size_t offset =
      (static_cast<std::size_t>(shard.index) + count - first % count) % count;
  return offset < per_arm ? 1 + (per_arm - 1 - offset) / count : 0;
}

std::size_t trial_memory_estimate(const StudyDefinition& study, const Shard& shard) {
  std::size_t bytes = 0;
  for (std::size_t a = 0; a < study.arms.size(); ++a) {
    // Strings (arm, status, message) beyond the struct.
    std::size_t per_trial = sizeof(TrialRecord) + 96;
    if (study.arms[a].side == StudySide::direct) {
      per_trial +=
          sizeof(double) * static_cast<std::size_t>(std::max(0, study.replay.output_points));
    }
    bytes += shard_trials_of_arm(study, shard, a) * per_trial;
  }
  return bytes;
}

std::size_t stream_trials(const StudyContext& context, const RunSettings& settings,
                          const TrialSink& sink) {
  const StudyDefinition& study = context.study();
  const std::size_t per_arm = study.levels.size() * static_cast<std::size_t>(study.trials);
  const std::size_t total = study.arms.size() * per_arm;
  const auto shard_index = static_cast<std::size_t>(settings.shard.index);
  const auto shard_count = static_cast<std::size_t>(settings.shard.count);
  const std::size_t count =
      total > shard_index ? (total - shard_index + shard_count - 1) / shard_count : 0;

  std::size_t done = 0;
  ordered_parallel_for(
      count, settings.threads, kReorderWindow,
      [&](std::size_t i) {
        if (settings.cancel && settings.cancel->load()) throw StudyCancelled();
        const std::size_t g = shard_index + i * shard_count;
        const std::size_t arm = g / per_arm, level = (g % per_arm) / study.trials;
        const int trial = static_cast<int>(g % study.trials);
        return context.run(arm, level, trial);
      },
      [&](TrialRecord&& record) {
        sink(std::move(record));
        if (settings.progress) settings.progress(++done, count);
      });
  return count;
}

std::vector<TrialRecord> run_trials(const StudyContext& context, const RunSettings& settings) {
  const StudyDefinition& study = context.study();
  const std::size_t total =
      study.arms.size() * study.levels.size() * static_cast<std::size_t>(study.trials);
  const std::size_t bytes = trial_memory_estimate(study, settings.shard);
  if (bytes > kMaxTrialMemoryBytes) {
    throw std::invalid_argument(
        "study: " + std::to_string(total) + " trials in " + std::to_string(settings.shard.count) +
        " part(s) need ~" + std::to_string(bytes >> 20) + " MiB of records per part, more than " +
        "the limit of " + std::to_string(kMaxTrialMemoryBytes >> 20) +
        " MiB held in memory: fewer trials or output points, or gaitlab study (which streams)");
  }
  std::vector<TrialRecord> records;
  stream_trials(context, settings, [&](TrialRecord&& r) { records.push_back(std::move(r)); });
  return records;
}

void sort_trials(std::vector<TrialRecord>& records, const StudyDefinition& study) {
  const auto arm_index = [&](const std::string& name) {
    for (std::size_t a = 0; a < study.arms.size(); ++a) {
      if (study.arms[a].name == name) return a;
    }
    throw std::invalid_argument("trial of an unknown arm '" + name + "'");
  };
  const auto key = [&](const TrialRecord& r) {
    return std::tuple(arm_index(r.arm), r.level_index, r.trial);
  };
  std::sort(records.begin(), records.end(),
            [&](const TrialRecord& a, const TrialRecord& b) { return key(a) < key(b); });
  for (std::size_t i = 1; i < records.size(); ++i) {
    if (key(records[i]) == key(records[i - 1])) {
      throw std::invalid_argument("trial " + std::to_string(records[i].trial) + " of arm " +
                                  records[i].arm + ", level " + std::to_string(records[i].level) +
                                  " appears twice");
    }
  }
}

}  // namespace gaitlab
