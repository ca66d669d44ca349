// A study's summary (summary.csv's measured rows) built from its trials as
// they arrive in the study's order (arm, level, trial): per arm and level
// the mean, median and 95th percentile of each metric, each event's rate
// with a 95 % Wilson interval and the statistics of its time, and with
// linear = on each direct arm's deviation at fixed fractions of tf. Only the
// current arm and level's metric values are held: the medians and
// percentiles are exact (order statistics of all the group's values), and
// the memory is 8 bytes per metric value of one group, whatever the number
// of groups (docs/studies.md, "Streaming").
#pragma once

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "experiments/study.hpp"
#include "experiments/trial.hpp"

namespace gaitlab {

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

// The fixed fractions of tf at which linear = on reports the deviation
// (deviation_deg_at_25pct_tf, ...), and the output point of each.
inline constexpr std::array<int, 2> kFixedPercents{25, 50};
std::string at_percent(int percent);  // "deviation_deg_at_25pct_tf"
std::size_t percent_index(int percent, int output_points);

class SummaryBuilder {
 public:
  // With `fixed_times` (the study; its linear = on), finish() also gives
  // the deviation at kFixedPercents per direct arm and level, among the
  // trials still running there, for every arm and level of the study.
  explicit SummaryBuilder(const StudyDefinition* fixed_times = nullptr);

  // The next record in the study's order (records of one arm and level
  // one after another).
  void add(const TrialRecord& record);
  // The rows: per group in arrival order its metrics, then the fixed-time
  // rows in the study's order.
  std::vector<SummaryRow> finish();

  // Metric values held now and at most so far (what the memory bound is).
  std::size_t held_values() const;
  std::size_t peak_held_values() const { return peak_; }

 private:
  struct Metric {
    std::string name;
    bool event;  // rate over the group's trials; else a distribution
    std::function<std::optional<double>(const TrialRecord&)> value;
    std::vector<double> values;
  };
  void open_group(const TrialRecord& first);
  void close_group();

  const StudyDefinition* fixed_times_;
  std::optional<TrialRecord> first_;  // the current group's first record (its curve dropped)
  std::size_t trials_ = 0;            // in the current group
  std::vector<Metric> metrics_;
  std::vector<std::vector<double>> at_fixed_;  // per kFixedPercents
  std::vector<SummaryRow> rows_;
  std::map<std::pair<std::size_t, int>, std::vector<SummaryRow>> fixed_rows_;  // (arm, level)
  std::size_t peak_ = 0;
};

// The summary of records already in the study's order (run_trials or
// sort_trials), without the fixed-time rows.
std::vector<SummaryRow> summarize(const std::vector<TrialRecord>& sorted_records);

// Wilson score interval at 95 % (z = 1.96) for k successes in n trials.
std::pair<double, double> wilson_interval(std::size_t k, std::size_t n);
// Linear interpolation between order statistics (R's type 7), p in [0, 1].
double percentile(std::vector<double> values, double p);

}  // namespace gaitlab
