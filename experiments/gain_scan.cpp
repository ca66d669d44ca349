#include "experiments/gain_scan.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "parallel/parallel_for.hpp"
#include "util/named_values.hpp"

namespace gaitlab {
namespace {

constexpr Named<ScanCriterion> kCriteria[] = {{ScanCriterion::any_violation, "any_violation"},
                                              {ScanCriterion::fall, "fall"}};

double median_of(std::vector<double> v) { return v.empty() ? 0.0 : percentile(std::move(v), 0.5); }

// Trials 0 .. n-1 of one (arm, level) of `context`, on `threads` threads,
// in trial order (each trial's record depends on its index alone).
std::vector<TrialRecord> run_level(const StudyContext& context, std::size_t level_index, int n,
                                   unsigned threads, const std::atomic<bool>* cancel) {
  std::vector<TrialRecord> out(static_cast<std::size_t>(n));
  parallel_for(out.size(), threads, [&](std::size_t k) {
    if (cancel && *cancel) throw StudyCancelled();
    out[k] = context.run(0, level_index, static_cast<int>(k));
  });
  return out;
}

class Scanner {
 public:
  Scanner(const FiveLinkModel& model, const PlannedMotion& plan, const StudyDefinition& study,
          const GainScanSettings& settings, const RunSettings& run)
      : model_(model), plan_(plan), study_(study), settings_(settings), run_(run) {}

  GainScanPoint evaluate(const StudyArm& arm, std::size_t level_index, double delay, double omega,
                         bool bisection) {
    const StudyDefinition s = point_study(arm, delay, omega);
    const StudyContext context(model_, plan_, s);
    const std::vector<TrialRecord> records =
        run_level(context, level_index, s.trials, run_.threads, run_.cancel);
    trials_run_ += records.size();
    GainScanPoint p{
        arm.name, study_.levels[level_index], delay, omega, records.size(), 0, 0, 0, 0, 0, 0,
        bisection};
    std::vector<double> shares, deviations;
    for (const TrialRecord& r : records) {
      if (violated(r, settings_.criterion)) ++p.violations;
      if (r.feedback_share) shares.push_back(*r.feedback_share);
      if (r.max_deviation) deviations.push_back(*r.max_deviation);
    }
    p.rate = static_cast<double>(p.violations) / static_cast<double>(p.trials);
    std::tie(p.rate_low, p.rate_high) = wilson_interval(p.violations, p.trials);
    p.median_share = median_of(shares);
    p.median_max_deviation = median_of(deviations);
    if (run_.progress) run_.progress(++points_done_, 0);
    return p;
  }

  // Trial 0's numerical floor at one point.
  StudyContext::TrialFloor floor(const StudyArm& arm, std::size_t level_index, double delay,
                                 double omega) const {
    const StudyContext context(model_, plan_, point_study(arm, delay, omega));
    return context.trial_floor(0, level_index, 0);
  }

  std::size_t trials_run() const { return trials_run_; }

 private:
  // The study of one point: the arm closed by the scan's law at omega and
  // delay. Every point runs trials 0 .. n-1 of a level: the same perturbations.
  StudyDefinition point_study(const StudyArm& arm, double delay, double omega) const {
    StudyDefinition s = study_;
    StudyArm closed = arm;
    closed.direct.feedback = settings_.feedback;
    closed.direct.feedback.omega = omega;
    closed.direct.feedback.delay = delay;
    s.arms = {closed};
    s.linear = false;
    // A run may end at its first failure: whether it failed is all a point
    // counts, and an unstable loop's flailing would cost most of the time.
    std::vector<EventKind>& stop = s.replay.events.stop_on;
    stop = {EventKind::fall};
    if (settings_.criterion == ScanCriterion::any_violation) {
      stop.assign(kViolationKinds.begin(), kViolationKinds.end());
      if (!s.replay.events.toe) std::erase(stop, EventKind::toe_scuff);
    }
    return s;
  }

  const FiveLinkModel& model_;
  const PlannedMotion& plan_;
  const StudyDefinition& study_;
  const GainScanSettings& settings_;
  const RunSettings& run_;
  std::size_t trials_run_ = 0, points_done_ = 0;
};

}  // namespace

void validate(const GainScanSettings& s) {
  if (s.feedback.law == FeedbackLaw::none) {
    throw std::invalid_argument("scan: law must be pd or computed_torque");
  }
  validate(s.feedback);
  if (s.feedback.kp) {
    throw std::invalid_argument("scan: the scan varies omega; per-joint gains (kp, kd) have none");
  }
  if (s.omegas.size() < 2) throw std::invalid_argument("scan: omegas needs at least two values");
  for (std::size_t i = 0; i < s.omegas.size(); ++i) {
    if (!(s.omegas[i] > 0) || !std::isfinite(s.omegas[i]) ||
        (i > 0 && !(s.omegas[i] > s.omegas[i - 1]))) {
      throw std::invalid_argument("scan: omegas must be positive, finite and increasing");
    }
  }
  if (s.delays.empty()) throw std::invalid_argument("scan: delays needs at least one value");
  for (double d : s.delays) {
    if (!(d >= 0 && d <= 1)) throw std::invalid_argument("scan: delays must lie in [0, 1] s");
  }
  if (!(s.target_rate > 0 && s.target_rate < 1)) {
    throw std::invalid_argument("scan: target must lie in (0, 1)");
  }
  if (s.bisection_steps < 0 || s.bisection_steps > 20) {
    throw std::invalid_argument("scan: bisection-steps must be in 0 .. 20");
  }
}

ScanCriterion parse_scan_criterion(const std::string& name) {
  return parse_named(kCriteria, name, "criterion");
}
std::string scan_criterion_name(ScanCriterion c) { return name_of(kCriteria, c); }

bool violated(const TrialRecord& r, ScanCriterion criterion) {
  if (r.status == "integrator_failure" || r.status == "diverged") return true;
  if (criterion == ScanCriterion::any_violation) return r.first_violation().has_value();
  for (std::size_t k = 0; k < kViolationKinds.size(); ++k) {
    if (kViolationKinds[k] == EventKind::fall && r.violation_times[k]) return true;
  }
  return false;
}

GainScanResult run_gain_scan(const FiveLinkModel& model, const PlannedMotion& plan,
                             const StudyDefinition& study, const GainScanSettings& settings,
                             const RunSettings& run) {
  validate(settings);
  validate(study);
  const auto began = std::chrono::steady_clock::now();
  Scanner scanner(model, plan, study, settings, run);
  GainScanResult out;
  const double target = settings.target_rate;
  for (const StudyArm& arm : study.arms) {
    if (arm.side != StudySide::direct) continue;
    if (arm.direct.feedback.active()) {
      throw std::invalid_argument("scan: arm." + arm.name +
                                  " has its own feedback; the scan closes the loop itself");
    }
    for (std::size_t li = 0; li < study.levels.size(); ++li) {
      for (double delay : settings.delays) {
        std::vector<GainScanPoint> points;
        for (double w : settings.omegas) {
          points.push_back(scanner.evaluate(arm, li, delay, w, false));
        }
        const auto passes = [&](const GainScanPoint& p) { return p.rate <= target; };
        const std::size_t grid = points.size();
        GainWindow window{arm.name, study.levels[li], delay, {}, {}, {}, {}, {}, {}, {}, 0, {}};
        std::size_t first = 0;
        while (first < grid && !passes(points[first])) ++first;
        if (first < grid) {
          // The first failing grid omega above the run that passes, before
          // the bisections append their points.
          std::size_t after = first;
          while (after < grid && passes(points[after])) ++after;
          const GainScanPoint upper_pass = points[after - 1];
          const std::optional<double> upper_fail =
              after < grid ? std::optional<double>(points[after].omega) : std::nullopt;
          // An edge between a passing and a failing omega, bisected in ln
          // omega: the last passing point and the last failing one.
          struct Edge {
            GainScanPoint pass;
            double fail;
          };
          const auto bisect = [&](GainScanPoint pass, double fail) {
            for (int k = 0; k < settings.bisection_steps; ++k) {
              const GainScanPoint p =
                  scanner.evaluate(arm, li, delay, std::sqrt(pass.omega * fail), true);
              points.push_back(p);
              if (passes(p)) {
                pass = p;
              } else {
                fail = p.omega;
              }
            }
            return Edge{pass, fail};
          };
          // Lower edge: between the failing grid omega below and the first passing one.
          GainScanPoint least = points[first];
          if (first > 0) {
            const Edge e = bisect(points[first], points[first - 1].omega);
            least = e.pass;
            window.least_bracket = e.fail;
          }
          window.least_omega = least.omega;
          window.share_at_least = least.median_share;
          // Upper edge, when a larger omega fails again (the delayed loop).
          if (upper_fail) {
            const Edge e = bisect(upper_pass, *upper_fail);
            window.greatest_omega = e.pass.omega;
            window.greatest_bracket = e.fail;
          }
        }
        window.floor_omega = window.least_omega.value_or(settings.omegas.back());
        window.floor = scanner.floor(arm, li, delay, window.floor_omega);
        std::sort(points.begin(), points.end(),
                  [](const GainScanPoint& a, const GainScanPoint& b) { return a.omega < b.omega; });
        for (const GainScanPoint& p : points) {
          if (p.rate_low <= target && target <= p.rate_high) {
            if (!window.uncertain_low) window.uncertain_low = p.omega;
            window.uncertain_high = p.omega;
          }
        }
        out.points.insert(out.points.end(), points.begin(), points.end());
        out.windows.push_back(window);
      }
    }
  }
  out.trials_run = scanner.trials_run();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return out;
}

}  // namespace gaitlab
