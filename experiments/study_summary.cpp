#include "experiments/study_summary.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <tuple>

namespace gaitlab {

std::string at_percent(int percent) {
  return "deviation_deg_at_" + std::to_string(percent) + "pct_tf";
}

std::size_t percent_index(int percent, int points) {
  return static_cast<std::size_t>(std::lround(percent / 100.0 * (points - 1)));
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

// Summed in arrival order, so that merged shards give the same bits.
void describe(SummaryRow& r, const std::vector<double>& values) {
  if (values.empty()) return;
  r.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  r.median = percentile(values, 0.5);
  r.p95 = percentile(values, 0.95);
}

using Value = std::function<std::optional<double>(const TrialRecord&)>;

}  // namespace

SummaryBuilder::SummaryBuilder(const StudyDefinition* fixed_times) : fixed_times_(fixed_times) {}

void SummaryBuilder::open_group(const TrialRecord& first) {
  first_ = first;
  first_->deviation_curve.clear();
  trials_ = 0;
  metrics_.clear();
  const auto distribution = [&](std::string name, Value v) {
    metrics_.push_back({std::move(name), false, std::move(v), {}});
  };
  const auto event = [&](std::string name, Value v) {
    metrics_.push_back({std::move(name), true, std::move(v), {}});
  };
  if (first.side == StudySide::direct) {
    distribution("max_deviation_deg", [](const TrialRecord& r) { return r.max_deviation; });
    distribution("final_deviation_deg", [](const TrialRecord& r) { return r.final_deviation; });
    if (first.feedback_share) {
      distribution("feedback_torque_share", [](const TrialRecord& r) { return r.feedback_share; });
      distribution("torque_limit_share", [](const TrialRecord& r) { return r.torque_limit_share; });
    }
    const char* exceed_names[] = {"exceeds_1deg", "exceeds_5deg", "exceeds_10deg"};
    for (std::size_t k = 0; k < 3; ++k) {
      event(exceed_names[k], [k](const TrialRecord& r) { return r.exceeds[k]; });
    }
    for (std::size_t k = 0; k < kViolationKinds.size(); ++k) {
      event(event_name(kViolationKinds[k]),
            [k](const TrialRecord& r) { return r.violation_times[k]; });
    }
    event("any_violation", [](const TrialRecord& r) { return r.first_violation(); });
    event(event_name(EventKind::early_touchdown),
          [](const TrialRecord& r) { return r.early_touchdown; });
    for (const char* status : {"integrator_failure", "diverged"}) {
      event(status, [status](const TrialRecord& r) {
        return r.status == status ? r.end_time : std::nullopt;
      });
    }
  } else {
    for (std::size_t j = 0; j < 5; ++j) {
      const std::string T = "T" + std::to_string(kLinkNumber[static_cast<Eigen::Index>(j)]);
      distribution("rms_error_" + T + "_Nm", [j](const TrialRecord& r) { return r.rms_error[j]; });
      distribution("peak_error_" + T + "_Nm",
                   [j](const TrialRecord& r) { return r.peak_error[j]; });
      distribution("interior_rms_error_" + T + "_Nm",
                   [j](const TrialRecord& r) { return r.interior_rms_error[j]; });
      distribution("own_relative_rms_error_" + T,
                   [j](const TrialRecord& r) { return r.own_relative_rms_error[j]; });
    }
    distribution("relative_rms_error", [](const TrialRecord& r) { return r.relative_rms_error; });
    distribution("relative_peak_error", [](const TrialRecord& r) { return r.relative_peak_error; });
    distribution("interior_relative_rms_error",
                 [](const TrialRecord& r) { return r.interior_relative_rms_error; });
    distribution("worst_joint_relative_rms_error",
                 [](const TrialRecord& r) { return r.worst_joint_relative_rms_error; });
  }
  at_fixed_.assign(fixed_times_ && first.side == StudySide::direct ? kFixedPercents.size() : 0, {});
}

void SummaryBuilder::add(const TrialRecord& r) {
  if (!first_ || r.arm != first_->arm || r.level_index != first_->level_index) {
    close_group();
    open_group(r);
  }
  ++trials_;
  for (Metric& m : metrics_) {
    if (const std::optional<double> x = m.value(r)) m.values.push_back(*x);
  }
  for (std::size_t k = 0; k < at_fixed_.size(); ++k) {
    const std::size_t i = percent_index(kFixedPercents[k], fixed_times_->replay.output_points);
    if (r.deviation_curve.size() > i) at_fixed_[k].push_back(r.deviation_curve[i]);
  }
  peak_ = std::max(peak_, held_values());
}

std::size_t SummaryBuilder::held_values() const {
  std::size_t n = 0;
  for (const Metric& m : metrics_) n += m.values.size();
  for (const std::vector<double>& v : at_fixed_) n += v.size();
  return n;
}

void SummaryBuilder::close_group() {
  if (!first_) return;
  const SummaryRow base{first_->arm, first_->side, first_->level, "", 0, {}, {}, {}, {}, {}, {}};
  for (const Metric& m : metrics_) {
    SummaryRow r = base;
    r.metric = m.name;
    r.n = m.values.size();
    if (m.event) {
      r.rate = static_cast<double>(m.values.size()) / static_cast<double>(trials_);
      std::tie(r.rate_low, r.rate_high) = wilson_interval(m.values.size(), trials_);
    }
    describe(r, m.values);
    rows_.push_back(std::move(r));
  }
  if (!at_fixed_.empty()) {
    const auto arm = std::find_if(fixed_times_->arms.begin(), fixed_times_->arms.end(),
                                  [&](const StudyArm& a) { return a.name == first_->arm; });
    if (arm == fixed_times_->arms.end()) {
      throw std::logic_error("summary: a trial of an arm not in the study: " + first_->arm);
    }
    std::vector<SummaryRow>& fixed = fixed_rows_[{
        static_cast<std::size_t>(arm - fixed_times_->arms.begin()), first_->level_index}];
    for (std::size_t k = 0; k < kFixedPercents.size(); ++k) {
      SummaryRow r = base;
      r.metric = at_percent(kFixedPercents[k]);
      r.n = at_fixed_[k].size();
      describe(r, at_fixed_[k]);
      fixed.push_back(std::move(r));
    }
  }
  first_.reset();
  metrics_.clear();
  at_fixed_.clear();
}

std::vector<SummaryRow> SummaryBuilder::finish() {
  close_group();
  std::vector<SummaryRow> rows = std::move(rows_);
  rows_.clear();
  if (!fixed_times_) return rows;
  // Every direct arm and level of the study, n = 0 where no trial ran.
  const StudyDefinition& study = *fixed_times_;
  for (std::size_t a = 0; a < study.arms.size(); ++a) {
    if (study.arms[a].side != StudySide::direct) continue;
    for (std::size_t l = 0; l < study.levels.size(); ++l) {
      const auto it = fixed_rows_.find({a, static_cast<int>(l)});
      for (std::size_t k = 0; k < kFixedPercents.size(); ++k) {
        if (it != fixed_rows_.end()) {
          rows.push_back(it->second[k]);
        } else {
          rows.push_back({study.arms[a].name,
                          StudySide::direct,
                          study.levels[l],
                          at_percent(kFixedPercents[k]),
                          0,
                          {},
                          {},
                          {},
                          {},
                          {},
                          {}});
        }
      }
    }
  }
  fixed_rows_.clear();
  return rows;
}

std::vector<SummaryRow> summarize(const std::vector<TrialRecord>& sorted_records) {
  SummaryBuilder builder;
  for (const TrialRecord& r : sorted_records) builder.add(r);
  return builder.finish();
}

}  // namespace gaitlab
