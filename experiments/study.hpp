// A sensitivity study as data: the plan, the noise levels, the trials per
// level, the seed, and the arms, each a side (direct or inverse) with its
// perturbations. Every perturbation scales with the level, so that a paired
// study puts both sides at matched relative noise.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "integrators/feedback.hpp"
#include "integrators/replay.hpp"
#include "integrators/sensitivity.hpp"
#include "signal/differentiation.hpp"
#include "trajectory/measured_record.hpp"

namespace gaitlab {

enum class StudySide { direct, inverse };
std::string study_side_name(StudySide s);
StudySide parse_study_side(const std::string& name);

// Direct side: the plan's torques, sampled at the study's rate, perturbed,
// drive a (possibly perturbed) model from a (possibly perturbed) start. Each
// entry multiplies the level; 0 switches the component off.
struct DirectPerturbation {
  // Torque noise on every sample: sigma_j = torque_noise * level * scale_j,
  // scale_j the RMS of the plan's T_j (relative) or 1 N m (absolute).
  double torque_noise = 0;
  double torque_cutoff = 0;  // Hz: > 0 makes the noise band-limited (zero-lag low-pass)
  double torque_bias = 0;    // a constant per joint and trial, N(0, (b level scale_j)^2)
  double torque_gain = 0;    // T_j * (1 + g level e_j), e_j ~ N(0, 1), per trial
  bool torque_absolute = false;
  // Modeling error: every length, COM distance, mass and inertia times
  // (1 + m level e), e ~ N(0, 1), or U(-1, 1) with model_uniform. The plan's
  // torques stay those of the nominal model (the paper's "modeling errors").
  double model_error = 0;
  bool model_uniform = false;
  // Initial-state error: angles + a level e rad, rates + r level e rad/s.
  double initial_angle = 0;
  double initial_rate = 0;
  // A tracking controller around the plan (integrators/feedback.hpp): every
  // perturbation above then runs closed loop. Its sensor-noise seed is drawn
  // per trial, after the perturbations (so arms stay paired).
  FeedbackSettings feedback;
};

// Inverse side: the plan's angles sampled at the study's rate plus Gaussian
// noise, differentiated, then inverse dynamics.
struct InversePerturbation {
  // sigma = angle_noise * level * (RMS excursion of the four moving joints'
  // angles about their means), or * level deg with angle_degrees.
  double angle_noise = 1;
  bool angle_degrees = false;
  Differentiation method = Differentiation::butterworth;
  DifferentiationSettings settings;
};

struct StudyArm {
  std::string name;
  StudySide side = StudySide::direct;
  DirectPerturbation direct;
  InversePerturbation inverse;
};

struct StudyDefinition {
  std::string name;
  std::vector<double> levels;
  int trials = 100;
  std::uint64_t seed = 1;
  double sample_rate = 100;  // Hz: the torque table (direct) and the kinematics (inverse)
  RecordMargins margins;     // the inverse side's record before and after the step
  ReplaySettings replay;     // integrator, events, output points, torque interpolation
  // linear = on: each direct arm also gets the linear theory's prediction
  // (experiments/linear_prediction.hpp) beside its Monte Carlo.
  bool linear = false;
  LinearSettings linear_settings;
  std::vector<StudyArm> arms;
};

// Throws std::invalid_argument naming the setting for an empty study, a
// negative level, a duplicate arm name, or an arm without perturbations.
void validate(const StudyDefinition& study);

}  // namespace gaitlab
