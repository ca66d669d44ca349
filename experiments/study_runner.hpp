// Runs a study's trials on several threads, or a deterministic shard of
// them, handing each record on in the study's order as it finishes
// (stream_trials: what `gaitlab study` writes from), or collecting them all
// (run_trials). The summary of the records is experiments/study_summary.hpp.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiments/study_summary.hpp"
#include "experiments/trial.hpp"

namespace gaitlab {

struct Shard {
  int index = 0;  // I of I/N: this part takes the trials whose global index % N == I
  int count = 1;  // N
};
Shard parse_shard(const std::string& text);  // "I/N"

struct RunSettings {
  unsigned threads = 0;  // 0: all cores
  Shard shard;
  // Called from worker threads, one call at a time, as the records reach
  // the sink in order (done, total); may be empty.
  std::function<void(std::size_t, std::size_t)> progress;
  // When set and it becomes true, run_trials starts no further trial and
  // throws StudyCancelled (an interrupt from the Python module, say).
  const std::atomic<bool>* cancel = nullptr;
};

class StudyCancelled : public std::runtime_error {
 public:
  StudyCancelled() : std::runtime_error("study: interrupted") {}
};

// Runs every (arm, level, trial) of the study in this shard and hands each
// record to `sink` in the study's order (arm, then level, then trial),
// whatever the threads (ordered_parallel_for: a reorder buffer keeps the
// records finished ahead of the next one, and no trial starts more than
// kReorderWindow ahead of it, so at most kReorderWindow + threads records
// are held at once). `sink` is called under a lock (one call at a time); an
// exception it throws stops the run and is rethrown. Returns the trials run.
using TrialSink = std::function<void(TrialRecord&&)>;
std::size_t stream_trials(const StudyContext& context, const RunSettings& settings,
                          const TrialSink& sink);
inline constexpr std::size_t kReorderWindow = 256;

// The same records collected in memory (tests, benchmarks, the Python
// module). Throws std::invalid_argument, before running, when this part's
// records would need more than kMaxTrialMemoryBytes (trial_memory_estimate).
std::vector<TrialRecord> run_trials(const StudyContext& context, const RunSettings& settings);

// run_trials holds every record: each holds its metrics and, on the direct
// side, a deviation curve of output-points doubles. 4 GiB is a sixth of
// these machines; `gaitlab study` streams and has no such limit.
inline constexpr std::size_t kMaxTrialMemoryBytes = std::size_t{4} << 30;
// How many trials of arm `arm` (global indices arm L T .. (arm + 1) L T - 1
// for L levels of T trials) shard `shard` runs.
std::size_t shard_trials_of_arm(const StudyDefinition& study, const Shard& shard, std::size_t arm);
// Bytes of the records of shard `shard` of `study` (an estimate from above).
std::size_t trial_memory_estimate(const StudyDefinition& study, const Shard& shard);

// Puts records from shards back in the study's order; throws
// std::invalid_argument on a duplicate (arm, level, trial).
void sort_trials(std::vector<TrialRecord>& records, const StudyDefinition& study);

}  // namespace gaitlab
