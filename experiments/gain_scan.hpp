// How much feedback the direct approach needs (docs/feedback.md): for each
// open-loop perturbation of a study, at each level and feedback delay, the
// Monte Carlo violation rate of the closed loop against its natural
// frequency omega, and the window of omega in which the rate is at most the
// target (5 %): its lower edge (enough feedback to hold the step) and, with
// delay, its upper edge (where the delayed loop itself destabilises the
// walker), each found by bisection in ln omega on the Monte Carlo estimate.
// Every point runs the same trials (common random numbers: the perturbation
// of trial k is the same at every omega and delay), so the rate curve is not
// noisier than the trials make it.
#pragma once

#include <optional>
#include <vector>

#include "experiments/study_runner.hpp"

namespace gaitlab {

// What counts as failing to hold the step: any constraint event (the
// issue's violation; with a plan whose swing foot grazes the ground, a
// millimetre's scuff), or a fall alone. Either way an integrator failure or
// a diverged run fails.
enum class ScanCriterion { any_violation, fall };
ScanCriterion parse_scan_criterion(const std::string& name);  // "any_violation", "fall"
std::string scan_criterion_name(ScanCriterion c);

struct GainScanSettings {
  FeedbackSettings feedback;   // law, zeta, sensor noise, limit; omega and delay scanned
  std::vector<double> omegas;  // rad/s, increasing, > 0: the grid
  std::vector<double> delays;  // s, each in [0, 1]
  ScanCriterion criterion = ScanCriterion::any_violation;
  double target_rate = 0.05;  // violation rate the window admits
  int bisection_steps = 5;    // per edge, each halving the bracket in ln omega
};
// Throws std::invalid_argument naming the setting.
void validate(const GainScanSettings& s);

// Whether a trial fails by `criterion`.
bool violated(const TrialRecord& r, ScanCriterion criterion);

struct GainScanPoint {
  std::string arm;
  double level = 0, delay = 0, omega = 0;
  std::size_t trials = 0, violations = 0;
  double rate = 0, rate_low = 0, rate_high = 0;  // 95 % Wilson interval
  double median_share = 0;                       // of the feedback torque (RMS)
  double median_max_deviation = 0;               // deg
  bool bisection = false;                        // from the bisection, not the grid
};

// One (arm, level, delay): the window's edges, each the omega at the end of
// its bisection (the bracket's inner end, where the estimate is at most the
// target), with the bracket's other end; empty when no evaluated omega
// reaches the target (lower) or the largest evaluated one still does (upper:
// no edge within the grid). `uncertain_*`: the smallest and largest
// evaluated omega whose rate interval holds the target, the range the trials
// cannot tell apart from it.
struct GainWindow {
  std::string arm;
  double level = 0, delay = 0;
  std::optional<double> least_omega, least_bracket;
  std::optional<double> greatest_omega, greatest_bracket;
  std::optional<double> uncertain_low, uncertain_high;
  std::optional<double> share_at_least;  // median feedback share at least_omega
  // The numerical floor of the point's trials (StudyContext::trial_floor,
  // trial 0 at the loop's own tolerances) at floor_omega: the least omega,
  // or the grid's largest when none holds the step.
  double floor_omega = 0;
  StudyContext::TrialFloor floor;
};

struct GainScanResult {
  std::vector<GainScanPoint> points;  // per arm, level, delay: by omega
  std::vector<GainWindow> windows;
  std::size_t trials_run = 0;
  double seconds = 0;
};

// `study`'s direct arms (open loop: their perturbations) on `plan`, each
// closed by settings.feedback at every (omega, delay). Inverse arms are
// skipped; an arm with its own feedback is refused.
GainScanResult run_gain_scan(const FiveLinkModel& model, const PlannedMotion& plan,
                             const StudyDefinition& study, const GainScanSettings& settings,
                             const RunSettings& run);

}  // namespace gaitlab
