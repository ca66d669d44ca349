#include "experiments/trial.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "model/dynamics.hpp"
#include "model/units.hpp"
#include "signal/noise.hpp"

namespace gaitlab {
namespace {

constexpr double kDeg = kDegPerRad;

// Every length, COM distance, mass and inertia times (1 + scale e). The
// multiplier is kept above 5 % and a COM on its link, so that even large
// levels give a valid model (docs/studies.md).
ModelParameters perturbed_parameters(const ModelParameters& nominal, double scale, bool uniform,
                                     Rng& rng) {
  ModelParameters p = nominal;
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> flat(-1.0, 1.0);
  for (const ParameterField& f : parameter_fields()) {
    if (f.key[0] == 'g') continue;  // gravity is not a body property
    const double e = uniform ? flat(rng) : normal(rng);
    p.*f.member *= std::max(0.05, 1.0 + scale * e);
  }
  p.D1 = std::min(p.D1, p.L1);
  p.D2 = std::min(p.D2, p.L2);
  p.D3 = std::min(p.D3, p.L3);
  p.D4 = std::min(p.D4, p.L4);
  return p;
}

// A trial's identity; the side's run fills in the rest.
TrialRecord trial_record(const StudyArm& arm, StudySide side, std::size_t level_index, double level,
                         int trial) {
  TrialRecord t;
  t.arm = arm.name;
  t.side = side;
  t.level_index = static_cast<int>(level_index);
  t.level = level;
  t.trial = trial;
  return t;
}

}  // namespace

std::optional<std::size_t> TrialRecord::first_violation_kind() const {
  std::optional<std::size_t> first;
  for (std::size_t k = 0; k < violation_times.size(); ++k) {
    if (violation_times[k] && (!first || *violation_times[k] < *violation_times[*first])) first = k;
  }
  return first;
}

std::optional<double> TrialRecord::first_violation() const {
  const std::optional<std::size_t> k = first_violation_kind();
  return k ? violation_times[*k] : std::nullopt;
}

StudyContext::StudyContext(FiveLinkModel model, PlannedMotion plan, const StudyDefinition& study,
                           std::optional<PlannedMotion> continuation)
    : model_(std::move(model)), plan_(std::move(plan)), study_(study) {
  validate(study_);
  const double fs = study_.sample_rate, tf = plan_.duration();
  // The direct side's table: exactly what `gaitlab replay --input sampled`
  // builds, so that a zero-noise trial is that replay, bit for bit.
  const PlanTorques exact(model_, plan_);
  const SampledTorques table = sample_torques(exact, fs, study_.replay.interpolation);
  torque_times_ = table.times();
  torque_samples_ = table.torques();
  torque_rms_.setZero();
  for (const Vector5& T : torque_samples_) torque_rms_ += T.cwiseAbs2();
  torque_rms_ = (torque_rms_ / static_cast<double>(torque_samples_.size())).cwiseSqrt();

  // The inverse side's kinematics, like motion capture: uniform, running on
  // before and after the step; errors are taken over the step only.
  record_ = measured_record(plan_, continuation ? &*continuation : nullptr, fs, study_.margins);
  const std::size_t first = record_.step_begin, n = record_.step_end - first;
  Vector5 mean = Vector5::Zero();
  plan_peak_torque_.setZero();
  for (std::size_t i = first; i < record_.step_end; ++i) {
    const KinematicSample s = plan_.at(record_.t[i]);
    plan_torques_.push_back(inverse_dynamics(model_, s.q, s.qd, s.qdd));
    plan_peak_torque_ = plan_peak_torque_.cwiseMax(plan_torques_.back().cwiseAbs());
    mean += s.q;
  }
  mean /= static_cast<double>(n);
  double square = 0;
  for (std::size_t i = first; i < record_.step_end; ++i) {
    square += (record_.q[i] - mean).head<4>().squaredNorm();
  }
  angle_rms_ = std::sqrt(square / (4.0 * n));
  interior_begin_ = interior_end_ = first;
  for (std::size_t i = first; i < record_.step_end; ++i) {
    const double t = record_.t[i];
    if (t < kInteriorFraction * tf) interior_begin_ = i + 1;
    if (t <= (1 - kInteriorFraction) * tf) interior_end_ = i + 1;
  }

  for (const StudyArm& arm : study_.arms) {
    differentiators_.push_back(
        arm.side == StudySide::inverse
            ? std::make_unique<Differentiator>(static_cast<int>(record_.t.size()), 1 / fs,
                                               arm.inverse.method, arm.inverse.settings)
            : nullptr);
    if (arm.side == StudySide::direct && study_.replay.input == ReplayInput::exact &&
        (arm.direct.torque_noise > 0 || arm.direct.torque_bias > 0 || arm.direct.torque_gain > 0)) {
      throw std::invalid_argument(
          "arm." + arm.name + ": torque perturbations need input = sampled (they act on samples)");
    }
  }
}

StudyContext::~StudyContext() = default;

TrialRecord StudyContext::run(std::size_t arm, std::size_t level_index, int trial) const {
  const double level = study_.levels.at(level_index);
  return study_.arms.at(arm).side == StudySide::direct
             ? run_direct(study_.arms[arm], level_index, level, trial)
             : run_inverse(arm, level_index, level, trial);
}

TrialRecord StudyContext::run_tightened(std::size_t arm, std::size_t level_index, int trial,
                                        double factor) const {
  if (study_.arms.at(arm).side != StudySide::direct) {
    throw std::invalid_argument("run_tightened: arm." + study_.arms[arm].name +
                                " is on the inverse side");
  }
  return run_direct(study_.arms[arm], level_index, study_.levels.at(level_index), trial, factor);
}

StudyContext::TrialFloor StudyContext::trial_floor(std::size_t arm, std::size_t level_index,
                                                   int trial) const {
  constexpr double kFactor = 100;
  const TrialRecord run = this->run(arm, level_index, trial);
  const TrialRecord tight = run_tightened(arm, level_index, trial, kFactor);
  const std::size_t n = std::min(run.deviation_curve.size(), tight.deviation_curve.size());
  TrialFloor out;
  for (std::size_t i = 0; i < n; ++i) {
    out.floor_deg =
        std::max(out.floor_deg, std::abs(run.deviation_curve[i] - tight.deviation_curve[i]));
  }
  const FeedbackSettings& loop = study_.arms[arm].direct.feedback;
  const IntegratorSettings used =
      loop.active() ? loop_integrator(study_.replay.integrator, loop) : study_.replay.integrator;
  out.rtol = used.rtol;
  out.atol = used.atol;
  out.steps = run.steps.value_or(0);
  out.tight_steps = tight.steps.value_or(0);
  return out;
}

TrialRecord StudyContext::unperturbed(std::size_t arm) const {
  // Level 0 switches every perturbation off; index and trial 0 name it.
  return study_.arms.at(arm).side == StudySide::direct ? run_direct(study_.arms[arm], 0, 0.0, 0)
                                                       : run_inverse(arm, 0, 0.0, 0);
}

TrialRecord StudyContext::run_direct(const StudyArm& arm, std::size_t level_index, double level,
                                     int trial, double tighten) const {
  const DirectPerturbation& p = arm.direct;
  // The same stream for every arm at (level, trial): common random numbers,
  // so arms differ by their perturbations, not by their luck.
  Rng rng = seeded_rng(study_.seed, {level_index, static_cast<std::uint64_t>(trial)});
  std::normal_distribution<double> normal(0.0, 1.0);

  std::vector<Vector5> torques = torque_samples_;
  const Vector5 scale = p.torque_absolute ? Vector5::Ones() : torque_rms_;
  if (p.torque_noise > 0 && level > 0) {
    for (Eigen::Index j = 0; j < 5; ++j) {
      const double sigma = p.torque_noise * level * scale(j);
      const std::vector<double> noise =
          p.torque_cutoff > 0
              ? band_limited_noise(rng, torques.size(), sigma, p.torque_cutoff, study_.sample_rate)
              : white_noise(rng, torques.size(), sigma);
      for (std::size_t i = 0; i < torques.size(); ++i) torques[i](j) += noise[i];
    }
  }
  if (p.torque_bias > 0 && level > 0) {
    Vector5 bias;
    for (Eigen::Index j = 0; j < 5; ++j) bias(j) = p.torque_bias * level * scale(j) * normal(rng);
    for (Vector5& T : torques) T += bias;
  }
  if (p.torque_gain > 0 && level > 0) {
    Vector5 gain;
    for (Eigen::Index j = 0; j < 5; ++j) gain(j) = 1 + p.torque_gain * level * normal(rng);
    for (Vector5& T : torques) T = T.cwiseProduct(gain);
  }
  const FiveLinkModel simulated =
      p.model_error > 0 && level > 0
          ? FiveLinkModel(perturbed_parameters(model_.parameters(), p.model_error * level,
                                               p.model_uniform, rng))
          : model_;
  const KinematicSample start = plan_.at(0.0);
  Vector5 q0 = start.q, qd0 = start.qd;
  if (p.initial_angle > 0 && level > 0) {
    for (Eigen::Index j = 0; j < 5; ++j) q0(j) += p.initial_angle * level * normal(rng);
  }
  if (p.initial_rate > 0 && level > 0) {
    for (Eigen::Index j = 0; j < 5; ++j) qd0(j) += p.initial_rate * level * normal(rng);
  }

  const PlanTorques exact(model_, plan_);
  std::unique_ptr<SampledTorques> sampled;
  if (study_.replay.input == ReplayInput::sampled) {
    sampled = std::make_unique<SampledTorques>(torque_times_, std::move(torques),
                                               study_.replay.interpolation);
  }
  const TorqueInput& input = sampled ? static_cast<const TorqueInput&>(*sampled) : exact;
  ReplaySettings settings = study_.replay;
  settings.integrator = tightened(settings.integrator, tighten);
  if (p.feedback.active()) {
    settings.feedback = p.feedback;
    settings.feedback.seed = rng();
  }
  const ReplayResult r = replay(ReplayCase{model_, simulated, input, q0, qd0}, plan_, settings);

  TrialRecord t = trial_record(arm, StudySide::direct, level_index, level, trial);
  t.status = simulation_status_name(r.simulation.status);
  t.message = r.simulation.message;
  t.end_time = r.simulation.trajectory.back().t;
  t.max_deviation = r.max_angle_deviation * kDeg;
  t.final_deviation = r.final_angle_deviation * kDeg;
  for (std::size_t k = 0; k < 3; ++k) t.exceeds[k] = r.first_exceeds[k];
  for (const Event& e : r.simulation.events) {
    for (std::size_t k = 0; k < kViolationKinds.size(); ++k) {
      if (e.kind == kViolationKinds[k] && !t.violation_times[k]) t.violation_times[k] = e.t;
    }
    if (e.kind == EventKind::early_touchdown && !t.early_touchdown) t.early_touchdown = e.t;
  }
  t.steps = static_cast<double>(r.simulation.stats.steps);
  if (r.feedback) {
    t.feedback_share = r.feedback->torque_share;
    t.torque_limit_share =
        *std::max_element(r.feedback->saturated_share.begin(), r.feedback->saturated_share.end());
  }
  for (const Vector5& a : r.deviation.angle)
    t.deviation_curve.push_back(a.cwiseAbs().maxCoeff() * kDeg);
  return t;
}

TrialRecord StudyContext::run_inverse(std::size_t arm_index, std::size_t level_index, double level,
                                      int trial) const {
  const StudyArm& arm = study_.arms[arm_index];
  const InversePerturbation& p = arm.inverse;
  Rng rng = seeded_rng(study_.seed, {level_index, static_cast<std::uint64_t>(trial)});
  const double sigma = p.angle_noise * level * (p.angle_degrees ? 1 / kDeg : angle_rms_);
  const std::size_t n = record_.t.size();

  // Noisy measured angles over the whole record (each joint's noise drawn in
  // turn), then their rates and accelerations.
  std::vector<Vector5> measured = record_.q;
  for (Eigen::Index j = 0; j < 5; ++j) {
    const std::vector<double> noise = white_noise(rng, n, sigma);
    for (std::size_t i = 0; i < n; ++i) measured[i](j) += noise[i];
  }
  const AngleDerivatives estimate =
      differentiate_angles(*differentiators_[arm_index], measured, sigma * sigma);
  // Errors over the step's samples, and over its interior.
  Vector5 square = Vector5::Zero(), interior = Vector5::Zero(), peak = Vector5::Zero();
  for (std::size_t i = record_.step_begin; i < record_.step_end; ++i) {
    const Vector5 error = inverse_dynamics(model_, estimate.q[i], estimate.qd[i], estimate.qdd[i]) -
                          plan_torques_[i - record_.step_begin];
    square += error.cwiseAbs2();
    if (i >= interior_begin_ && i < interior_end_) interior += error.cwiseAbs2();
    peak = peak.cwiseMax(error.cwiseAbs());
  }
  TrialRecord t = trial_record(arm, StudySide::inverse, level_index, level, trial);
  t.status = "estimated";
  const double steps = static_cast<double>(record_.step_end - record_.step_begin);
  const double interior_steps =
      static_cast<double>(std::max<std::size_t>(interior_end_ - interior_begin_, 1));
  const Vector5 rms = (square / steps).cwiseSqrt();
  const Vector5 interior_rms = (interior / interior_steps).cwiseSqrt();
  // Each joint against its own peak |T|: the ankle's 168 N m peak is not
  // hidden behind the stance knee's 521 N m (plan peaks are never 0 on a
  // step that moves; a zero one gives inf, which the files write as such).
  const Vector5 own = rms.cwiseQuotient(plan_peak_torque_);
  Eigen::Index worst = 0;
  own.maxCoeff(&worst);
  for (Eigen::Index j = 0; j < 5; ++j) {
    t.rms_error[j] = rms(j);
    t.peak_error[j] = peak(j);
    t.interior_rms_error[j] = interior_rms(j);
    t.own_relative_rms_error[j] = own(j);
  }
  // The aggregates against one scale for all joints: the plan's largest |T|.
  const double scale = plan_peak_torque_.maxCoeff();
  t.relative_rms_error = rms.maxCoeff() / scale;
  t.relative_peak_error = peak.maxCoeff() / scale;
  t.interior_relative_rms_error = interior_rms.maxCoeff() / scale;
  t.worst_joint = static_cast<int>(worst);
  t.worst_joint_relative_rms_error = own(worst);
  return t;
}

}  // namespace gaitlab
