#include "experiments/study.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include "util/format_double.hpp"
#include "util/named_values.hpp"

namespace gaitlab {

namespace {
constexpr Named<StudySide> kSides[] = {{StudySide::direct, "direct"},
                                       {StudySide::inverse, "inverse"}};
}  // namespace

std::string study_side_name(StudySide s) { return name_of(kSides, s); }
StudySide parse_study_side(const std::string& name) { return parse_named(kSides, name, "side"); }

void validate(const StudyDefinition& s) {
  if (s.levels.empty()) throw std::invalid_argument("study: levels must list at least one level");
  // A level scales each perturbation's own unit (a torque's RMS, a
  // parameter, the angles' excursion): 10, a thousand per cent, is beyond
  // any measurement and keeps every perturbed sample finite (issue 35, D7).
  for (double level : s.levels) {
    if (!std::isfinite(level) || level < 0 || level > 10) {
      throw std::invalid_argument("study: levels must be in 0 .. 10, not " + format_double(level));
    }
  }
  if (s.trials < 1) throw std::invalid_argument("study: trials must be at least 1");
  if (!(s.sample_rate > 0)) throw std::invalid_argument("study: fs must be positive");
  for (double m : {s.margins.before, s.margins.after}) {
    if (!(m >= 0) || !std::isfinite(m)) {
      throw std::invalid_argument(
          "study: margin-before and margin-after must be finite, not negative");
    }
  }
  if (s.arms.empty()) throw std::invalid_argument("study: no [arm.NAME] sections");
  std::set<std::string> names;
  for (const StudyArm& a : s.arms) {
    if (!names.insert(a.name).second)
      throw std::invalid_argument("study: arm '" + a.name + "' twice");
    if (a.side == StudySide::direct) {
      const DirectPerturbation& d = a.direct;
      for (double v : {d.torque_noise, d.torque_cutoff, d.torque_bias, d.torque_gain, d.model_error,
                       d.initial_angle, d.initial_rate}) {
        if (!std::isfinite(v) || v < 0) {
          throw std::invalid_argument("arm." + a.name +
                                      ": perturbation scales must be finite and not negative");
        }
      }
      if (d.feedback.active()) {
        try {
          validate(d.feedback);
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument("arm." + a.name + ": " + e.what());
        }
        if (s.linear) {
          throw std::invalid_argument("arm." + a.name +
                                      ": linear = on predicts open-loop arms only; this one has "
                                      "feedback (set linear = off)");
        }
      }
    } else if (!(a.inverse.angle_noise >= 0)) {
      throw std::invalid_argument("arm." + a.name + ": angle-noise must not be negative");
    } else if (a.direct.feedback.active()) {
      throw std::invalid_argument("arm." + a.name + ": feedback is for direct arms");
    }
  }
}

}  // namespace gaitlab
