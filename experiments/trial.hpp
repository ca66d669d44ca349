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
#include "trajectory/measured_record.hpp"
#include "trajectory/planned_motion.hpp"

namespace gaitlab {

// The violation events a direct trial times, in this order in records and
// files: the posture's, then the stance foot's contact (docs/direct.md).
inline constexpr std::array<EventKind, 10> kViolationKinds{EventKind::ankle_scuff,
                                                           EventKind::toe_scuff,
                                                           EventKind::stance_knee_hyperextension,
                                                           EventKind::swing_knee_hyperextension,
                                                           EventKind::trunk_tilt,
                                                           EventKind::fall,
                                                           EventKind::heel_rise,
                                                           EventKind::toe_lift,
                                                           EventKind::lift_off,
                                                           EventKind::slip};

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
  std::array<std::optional<double>, 3> exceeds;  // s, first above 1, 5, 10 deg
  std::array<std::optional<double>, kViolationKinds.size()>
      violation_times;  // s, first of each kViolationKinds
  // s, where the swing foot landed within the early-touchdown window before
  // the planned touchdown (it ends the run; not a violation).
  std::optional<double> early_touchdown;
  std::optional<double> steps;
  // With feedback: the loop's share of the plan's torque (RMS) and the
  // largest share of samples any joint spent at the torque limit.
  std::optional<double> feedback_share;
  std::optional<double> torque_limit_share;
  // The largest joint-angle deviation (deg) at each of the replay's output
  // times, up to where the run ended (for deviation-band figures).
  std::vector<double> deviation_curve;
  // Inverse side, over the step's samples (0 <= t <= tf) of the padded
  // record: each joint's torque error (T order), N m, its RMS relative to
  // that joint's own peak |T| in the plan, and the aggregates: the largest
  // joint RMS and peak error relative to the plan's largest |T| (any joint),
  // and the worst joint by its own peak. "Interior" repeats the RMS over
  // the step without its first and last tenth (kInteriorFraction), where a
  // filter's ends and the start from rest sit.
  std::array<std::optional<double>, 5> rms_error;
  std::array<std::optional<double>, 5> peak_error;
  std::array<std::optional<double>, 5> interior_rms_error;
  std::array<std::optional<double>, 5> own_relative_rms_error;
  std::optional<double> relative_rms_error;
  std::optional<double> relative_peak_error;
  std::optional<double> interior_relative_rms_error;
  std::optional<double> worst_joint_relative_rms_error;
  std::optional<int> worst_joint;  // index in T order (0 .. 4)

  std::optional<double> first_violation() const;            // the earliest violation time, if any
  std::optional<std::size_t> first_violation_kind() const;  // its index in kViolationKinds
};

// The share of the step at each end that "interior" leaves out.
inline constexpr double kInteriorFraction = 0.1;

// What every trial shares, computed once per study: the plan's torques at
// the study's sampling clock and their RMS, the measured record (the
// plan's angles on a clock padded before and after the step) and the
// plan's torques at its step samples, and one differentiator per inverse arm.
class StudyContext {
 public:
  // `continuation`: the plan's steady step after touchdown, if it has one
  // (for the measured record's margin after the step).
  StudyContext(FiveLinkModel model, PlannedMotion plan, const StudyDefinition& study,
               std::optional<PlannedMotion> continuation = std::nullopt);
  ~StudyContext();

  const FiveLinkModel& model() const { return model_; }
  const PlannedMotion& plan() const { return plan_; }
  const StudyDefinition& study() const { return study_; }

  TrialRecord run(std::size_t arm, std::size_t level_index, int trial) const;
  // A direct trial with the integrator's rtol and atol divided by
  // `factor`, the loop's included: what measures the trial's numerical floor.
  TrialRecord run_tightened(std::size_t arm, std::size_t level_index, int trial,
                            double factor) const;
  // A direct trial's numerical floor: the trial against run_tightened(...,
  // 100), the largest difference of their worst-joint deviation curves
  // (deg; a lower bound on the angle error), at the arm's own rtol and atol
  // (a loop's tolerance factor included).
  struct TrialFloor {
    double rtol = 0, atol = 0;
    long steps = 0, tight_steps = 0;
    double floor_deg = 0;
  };
  TrialFloor trial_floor(std::size_t arm, std::size_t level_index, int trial) const;

  // The scales the levels multiply, for reports: each joint's torque RMS
  // over the plan (N m), the angles' pooled RMS excursion (rad), and the
  // plan's largest |T| (N m), the inverse side's error unit.
  const Vector5& torque_rms() const { return torque_rms_; }
  double angle_rms() const { return angle_rms_; }
  double plan_peak_torque() const { return plan_peak_torque_.maxCoeff(); }
  const Vector5& plan_joint_peak_torque() const { return plan_peak_torque_; }
  const MeasuredRecord& record() const { return record_; }
  // The direct side's torque table before any perturbation (times, T).
  const std::vector<double>& torque_times() const { return torque_times_; }
  const std::vector<Vector5>& torque_samples() const { return torque_samples_; }
  // Each arm unperturbed (level 0): the direct replay with the study's
  // input, or the inverse estimate from noise-free samples. Its numbers are
  // the arm's floor: what the instruments alone do.
  TrialRecord unperturbed(std::size_t arm) const;

 private:
  TrialRecord run_direct(const StudyArm& arm, std::size_t level_index, double level, int trial,
                         double tighten = 1) const;
  TrialRecord run_inverse(std::size_t arm, std::size_t level_index, double level, int trial) const;

  FiveLinkModel model_;
  PlannedMotion plan_;
  StudyDefinition study_;
  std::vector<double> torque_times_;  // the direct side's torque table
  std::vector<Vector5> torque_samples_;
  Vector5 torque_rms_;
  MeasuredRecord record_;              // t = i / fs, padded before and after [0, tf]
  std::vector<Vector5> plan_torques_;  // at the record's step samples
  std::size_t interior_begin_ = 0, interior_end_ = 0;  // interior samples, indices of the record
  Vector5 plan_peak_torque_;                           // per joint, over the step samples
  double angle_rms_ = 0;  // pooled over th1..th4 on the step, about their means
  std::vector<std::unique_ptr<Differentiator>> differentiators_;  // per arm (null for direct)
};

}  // namespace gaitlab
