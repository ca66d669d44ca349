// Runs a study's trials on several threads, or a deterministic shard of them,
// and summarizes them: per arm and level, the mean, median and 95th
// percentile of each metric, each violation's rate with a 95 % Wilson
// interval, and the median time to it.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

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
  // Called from worker threads as trials finish (done, total); may be empty.
  std::function<void(std::size_t, std::size_t)> progress;
  // When set and it becomes true, run_trials starts no further trial and
  // throws StudyCancelled (an interrupt from the Python module, say).
  const std::atomic<bool>* cancel = nullptr;
};

class StudyCancelled : public std::runtime_error {
 public:
  StudyCancelled() : std::runtime_error("study: interrupted") {}
};

// Every (arm, level, trial) of the study in this shard, in the study's order
// (arm, then level, then trial); the records do not depend on the threads.
// Throws std::invalid_argument, before allocating, when this part's records
// would need more than kMaxTrialMemoryBytes (trial_memory_estimate).
std::vector<TrialRecord> run_trials(const StudyContext& context, const RunSettings& settings);

// The records of one part live in memory until they are written: each holds
// its metrics and, on the direct side, a deviation curve of output-points
// doubles. 4 GiB is a sixth of these machines; a larger study runs in shards.
inline constexpr std::size_t kMaxTrialMemoryBytes = std::size_t{4} << 30;
// Bytes of the records of shard `shard` of `study` (an estimate from above).
std::size_t trial_memory_estimate(const StudyDefinition& study, const Shard& shard);

// Puts records from shards back in the study's order; throws
// std::invalid_argument on a duplicate (arm, level, trial).
void sort_trials(std::vector<TrialRecord>& records, const StudyDefinition& study);

// One statistic row: for a distribution metric mean, median and p95 are set
// and rate is empty; for an event metric rate and its interval are set and
// mean, median, p95 describe the event's time among the trials that had it.
struct SummaryRow {
  std::string arm;
  StudySide side;
  double level;
  std::string metric;
  std::size_t n;  // trials (distribution) or trials with the event (event)
  std::optional<double> mean, median, p95;
  std::optional<double> rate, rate_low, rate_high;
};

// `sorted_records` in the study's order (run_trials or sort_trials).
std::vector<SummaryRow> summarize(const std::vector<TrialRecord>& sorted_records);

// Wilson score interval at 95 % (z = 1.96) for k successes in n trials.
std::pair<double, double> wilson_interval(std::size_t k, std::size_t n);
// Linear interpolation between order statistics (R's type 7), p in [0, 1].
double percentile(std::vector<double> values, double p);

}  // namespace gaitlab
