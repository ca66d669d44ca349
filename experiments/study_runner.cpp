#include "experiments/study_runner.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include "parallel/parallel_for.hpp"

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

std::size_t trial_memory_estimate(const StudyDefinition& study, const Shard& shard) {
  const std::size_t per_arm = study.levels.size() * static_cast<std::size_t>(study.trials);
  const auto count = static_cast<std::size_t>(shard.count);
  std::size_t bytes = 0;
  for (const StudyArm& arm : study.arms) {
    // Strings (arm, status, message) beyond the struct, and the index list.
    std::size_t per_trial = sizeof(TrialRecord) + 96 + sizeof(std::size_t);
    if (arm.side == StudySide::direct) {
      per_trial +=
          sizeof(double) * static_cast<std::size_t>(std::max(0, study.replay.output_points));
    }
    bytes += (per_arm + count - 1) / count * per_trial;
  }
  return bytes;
}

std::vector<TrialRecord> run_trials(const StudyContext& context, const RunSettings& settings) {
  const StudyDefinition& study = context.study();
  const std::size_t per_arm = study.levels.size() * static_cast<std::size_t>(study.trials);
  const std::size_t total = study.arms.size() * per_arm;
  const std::size_t bytes = trial_memory_estimate(study, settings.shard);
  if (bytes > kMaxTrialMemoryBytes) {
    const std::size_t parts = (bytes / kMaxTrialMemoryBytes + 1) * settings.shard.count;
    throw std::invalid_argument(
        "study: " + std::to_string(total) + " trials in " + std::to_string(settings.shard.count) +
        " part(s) need ~" + std::to_string(bytes >> 20) + " MiB of records per part, more than " +
        "the limit of " + std::to_string(kMaxTrialMemoryBytes >> 20) +
        " MiB: fewer trials or output points, or --shard I/N with N >= " + std::to_string(parts));
  }
  std::vector<std::size_t> mine;  // global indices of this shard
  for (std::size_t g = settings.shard.index; g < total; g += settings.shard.count)
    mine.push_back(g);
  std::vector<TrialRecord> records(mine.size());
  std::atomic<std::size_t> done{0};
  parallel_for(mine.size(), settings.threads, [&](std::size_t i) {
    if (settings.cancel && settings.cancel->load()) throw StudyCancelled();
    const std::size_t g = mine[i];
    const std::size_t arm = g / per_arm, level = (g % per_arm) / study.trials;
    const int trial = static_cast<int>(g % study.trials);
    records[i] = context.run(arm, level, trial);
    const std::size_t finished = ++done;
    if (settings.progress) settings.progress(finished, mine.size());
  });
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

std::pair<double, double> wilson_interval(std::size_t k, std::size_t n) {
  if (n == 0) return {0.0, 1.0};
  const double z = 1.959963984540054, p = static_cast<double>(k) / n, z2n = z * z / n;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2n / (4 * n)) / (1 + z2n);
  // At k = 0 (k = n) the bound is 0 (1) exactly; rounding would leave 3e-17.
  return {k == 0 ? 0.0 : std::max(0.0, centre - half), k == n ? 1.0 : std::min(1.0, centre + half)};
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) throw std::invalid_argument("percentile of no values");
  std::sort(v.begin(), v.end());
  const double h = (v.size() - 1) * p;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (h - lo) * (v[hi] - v[lo]);
}

namespace {

// Sums in a fixed order so that merged shards give the same bits.
double mean_of(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

void add_distribution(std::vector<SummaryRow>& rows, const SummaryRow& base,
                      const std::string& metric, const std::vector<double>& values) {
  SummaryRow r = base;
  r.metric = metric;
  r.n = values.size();
  if (!values.empty()) {
    r.mean = mean_of(values);
    r.median = percentile(values, 0.5);
    r.p95 = percentile(values, 0.95);
  }
  rows.push_back(r);
}

void add_event(std::vector<SummaryRow>& rows, const SummaryRow& base, const std::string& metric,
               const std::vector<double>& times, std::size_t trials) {
  SummaryRow r = base;
  r.metric = metric;
  r.n = times.size();
  r.rate = static_cast<double>(times.size()) / static_cast<double>(trials);
  std::tie(r.rate_low, r.rate_high) = wilson_interval(times.size(), trials);
  if (!times.empty()) {
    r.mean = mean_of(times);
    r.median = percentile(times, 0.5);
    r.p95 = percentile(times, 0.95);
  }
  rows.push_back(r);
}

}  // namespace

std::vector<SummaryRow> summarize(const std::vector<TrialRecord>& records) {
  std::vector<SummaryRow> rows;
  std::size_t begin = 0;
  while (begin < records.size()) {
    std::size_t end = begin;
    while (end < records.size() && records[end].arm == records[begin].arm &&
           records[end].level_index == records[begin].level_index) {
      ++end;
    }
    const std::size_t n = end - begin;
    const TrialRecord& first = records[begin];
    const SummaryRow base{first.arm, first.side, first.level, "", 0, {}, {}, {}, {}, {}, {}};
    const auto collect = [&](auto get) {
      std::vector<double> v;
      for (std::size_t i = begin; i < end; ++i) {
        if (const std::optional<double> x = get(records[i])) v.push_back(*x);
      }
      return v;
    };
    if (first.side == StudySide::direct) {
      add_distribution(rows, base, "max_deviation_deg",
                       collect([](const TrialRecord& r) { return r.max_deviation; }));
      add_distribution(rows, base, "final_deviation_deg",
                       collect([](const TrialRecord& r) { return r.final_deviation; }));
      if (first.feedback_share) {
        add_distribution(rows, base, "feedback_torque_share",
                         collect([](const TrialRecord& r) { return r.feedback_share; }));
        add_distribution(rows, base, "torque_limit_share",
                         collect([](const TrialRecord& r) { return r.torque_limit_share; }));
      }
      const char* exceed_names[] = {"exceeds_1deg", "exceeds_5deg", "exceeds_10deg"};
      for (std::size_t k = 0; k < 3; ++k) {
        add_event(rows, base, exceed_names[k],
                  collect([&](const TrialRecord& r) { return r.exceeds[k]; }), n);
      }
      for (std::size_t k = 0; k < kViolationKinds.size(); ++k) {
        add_event(rows, base, event_name(kViolationKinds[k]),
                  collect([&](const TrialRecord& r) { return r.violation_times[k]; }), n);
      }
      add_event(rows, base, "any_violation",
                collect([](const TrialRecord& r) { return r.first_violation(); }), n);
      for (const char* status : {"integrator_failure", "diverged"}) {
        add_event(rows, base, status, collect([&](const TrialRecord& r) {
                    return r.status == status ? r.end_time : std::nullopt;
                  }),
                  n);
      }
    } else {
      for (Eigen::Index j = 0; j < 5; ++j) {
        const std::string T = "T" + std::to_string(kLinkNumber[j]);
        add_distribution(rows, base, "rms_error_" + T + "_Nm",
                         collect([&](const TrialRecord& r) { return r.rms_error[j]; }));
        add_distribution(rows, base, "peak_error_" + T + "_Nm",
                         collect([&](const TrialRecord& r) { return r.peak_error[j]; }));
        add_distribution(rows, base, "interior_rms_error_" + T + "_Nm",
                         collect([&](const TrialRecord& r) { return r.interior_rms_error[j]; }));
        add_distribution(
            rows, base, "own_relative_rms_error_" + T,
            collect([&](const TrialRecord& r) { return r.own_relative_rms_error[j]; }));
      }
      add_distribution(rows, base, "relative_rms_error",
                       collect([](const TrialRecord& r) { return r.relative_rms_error; }));
      add_distribution(rows, base, "relative_peak_error",
                       collect([](const TrialRecord& r) { return r.relative_peak_error; }));
      add_distribution(rows, base, "interior_relative_rms_error",
                       collect([](const TrialRecord& r) { return r.interior_relative_rms_error; }));
      add_distribution(
          rows, base, "worst_joint_relative_rms_error",
          collect([](const TrialRecord& r) { return r.worst_joint_relative_rms_error; }));
    }
    begin = end;
  }
  return rows;
}

}  // namespace gaitlab
