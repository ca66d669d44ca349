// One trial of a sensitivity study, reproducible from (seed, level, trial)
// alone: a direct-side replay with perturbed torques, model or start, or an
// inverse-side estimate of the torques from noisy sampled angles.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "experiments/study.hpp"
#include "model/five_link_model.hpp"
#include "trajectory/planned_motion.hpp"

namespace gaitlab {

// The violation events a direct trial times, in this order in records and files.
inline constexpr std::array<EventKind, 6> kViolationKinds{EventKind::ankle_scuff,
                                                          EventKind::toe_scuff,
                                                          EventKind::stance_knee_hyperextension,
                                                          EventKind::swing_knee_hyperextension,
                                                          EventKind::trunk_tilt,
                                                          EventKind::fall};

struct TrialRecord {
  std::string arm;
  StudySide side = StudySide::direct;
  int level_index = 0;
  double level = 0;
  int trial = 0;
  std::string status;  // direct: the simulation's status; inverse: "estimated"
  std::string message;
  // Direct side.
  std::optional<double> end_time;       // s, where the run ended
  std::optional<double> max_deviation;  // deg, largest joint-angle deviation from the plan
  std::optional<double> final_deviation;
  std::array<std::optional<double>, 3> exceeds;          // s, first above 1, 5, 10 deg
  std::array<std::optional<double>, 6> violation_times;  // s, first of each kViolationKinds
  std::optional<double> steps;
  // The largest joint-angle deviation (deg) at each of the replay's output
  // times, up to where the run ended (for deviation-band figures).
  std::vector<double> deviation_curve;
  // Inverse side: torque error per joint (T order), N m, and the largest
  // over joints relative to the plan's largest |T| (any joint, any time).
  std::array<std::optional<double>, 5> rms_error;
  std::array<std::optional<double>, 5> peak_error;
  std::optional<double> relative_rms_error;
  std::optional<double> relative_peak_error;

  std::optional<double> first_violation() const;            // the earliest violation time, if any
  std::optional<std::size_t> first_violation_kind() const;  // its index in kViolationKinds
};

// What every trial shares, computed once per study: the plan's torques at
// the study's sampling clock and their RMS, the plan's angles and torques at
// the kinematic samples, and one differentiator per inverse arm.
class StudyContext {
 public:
  StudyContext(FiveLinkModel model, PlannedMotion plan, const StudyDefinition& study);
  ~StudyContext();

  const FiveLinkModel& model() const { return model_; }
  const PlannedMotion& plan() const { return plan_; }
  const StudyDefinition& study() const { return study_; }

  TrialRecord run(std::size_t arm, std::size_t level_index, int trial) const;

  // The scales the levels multiply, for reports: each joint's torque RMS
  // over the plan (N m), the angles' pooled RMS excursion (rad), and the
  // plan's largest |T| (N m), the inverse side's error unit.
  const Vector5& torque_rms() const { return torque_rms_; }
  double angle_rms() const { return angle_rms_; }
  double plan_peak_torque() const { return plan_peak_torque_.maxCoeff(); }

 private:
  TrialRecord run_direct(const StudyArm& arm, std::size_t level_index, int trial) const;
  TrialRecord run_inverse(std::size_t arm, std::size_t level_index, int trial) const;

  FiveLinkModel model_;
  PlannedMotion plan_;
  StudyDefinition study_;
  std::vector<double> torque_times_;  // the direct side's torque table
  std::vector<Vector5> torque_samples_;
  Vector5 torque_rms_;
  std::vector<double> kinematic_times_;  // t = i / fs over [0, tf]
  std::vector<Vector5> angle_samples_;
  std::vector<Vector5> plan_torques_;  // at kinematic_times_
  Vector5 plan_peak_torque_;
  double angle_rms_ = 0;  // pooled over th1..th4, about their means
  std::vector<std::unique_ptr<Differentiator>> differentiators_;  // per arm (null for direct)
};

}  // namespace gaitlab
