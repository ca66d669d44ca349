// Feedback around a planned motion (docs/feedback.md): the torque input of a
// direct-dynamics run plus a tracking controller's correction, computed from
// the state as a sensor reports it (with noise, and a delay taken from the
// run's own history), saturated per joint.
//   pd:               T_fb = B^-1 M(q_plan) (w^2 e + 2 zeta w e'), a PD whose
//                     gain matrices come from the plan's mass matrix (B the
//                     map from joint torques to generalized forces, spec
//                     model.md); no model terms at the measured state
//   pd with per-joint gains (kp, kd given): each joint's torque from its own
//                     angle, T_j = kp_j (phi_plan - phi_m)_j + kd_j (dphi), phi
//                     the chain's joint angles (model/joint_angles.hpp), to
//                     which T_j is conjugate; omega and zeta then unused
//   computed_torque:  T_fb = ID_c(q_m, qd_m, qdd_plan + 2 zeta w e' + w^2 e)
//                          - ID_c(q_plan, qd_plan, qdd_plan)
// with e = q_plan(t - delay) - q_m, q_m the measured angles at t - delay, and
// ID_c the inverse dynamics of the controller's own model. Both corrections
// vanish on the plan, so a loop around an unperturbed exact replay leaves it
// where the open loop does.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "integrators/ode_integrator.hpp"
#include "integrators/recent_by_time.hpp"
#include "integrators/torque_input.hpp"
#include "model/five_link_model.hpp"
#include "model/link_trig.hpp"
#include "trajectory/planned_motion.hpp"

namespace gaitlab {

enum class FeedbackLaw { none, pd, computed_torque };
FeedbackLaw parse_feedback_law(const std::string& name);  // "none", "pd", "computed_torque"
std::string feedback_law_name(FeedbackLaw law);

struct FeedbackSettings {
  FeedbackLaw law = FeedbackLaw::none;
  double omega = 10;  // rad/s, the closed loop's natural frequency
  double zeta = 1;    // damping ratio
  // pd only: the gains from the plan's whole mass matrix (false) or from its
  // diagonal alone, Kp = M_jj w^2 per coordinate (true; its modes then reach
  // w sqrt(lambda_max(M^-1 diag M)), docs/feedback.md).
  bool pd_diagonal = false;
  // pd only: per-joint gains in T order (T1, T2, T3, T4, T6), N m/rad and
  // N m s/rad, instead of omega and zeta.
  std::optional<Vector5> kp, kd;
  double delay = 0;  // s, between the state and the torque it causes
  // Sensor noise on each fed-back angle (rad) and rate (rad/s): independent
  // samples at sensor_rate, cubic between them (so that the right-hand side
  // stays smooth for the integrator), drawn from `seed`.
  double angle_noise = 0;
  double rate_noise = 0;
  double sensor_rate = 100;  // Hz
  std::uint64_t seed = 1;
  double torque_limit = 0;  // N m, |T_j| <= limit on the applied torque (0: none)
  // The controller's model: the plan's (false: a model error then tests the
  // plant and the controller alike) or the simulated one.
  bool controller_knows_simulated_model = false;
  // The loop's rtol and atol are the run's times this factor (> 1 loosens).
  // A loop damps the integration error an open loop amplifies: at one
  // tolerance the closed loop comes out far more accurate than the open loop
  // it is compared with, at more steps, resolving transients far below
  // anything reported. A factor of 100 gives it the open loop's accuracy
  // (docs/feedback.md, "Performance"); each arm's floor says so.
  double tolerance_factor = 1;
  // A loop runs when there is a law or a torque limit.
  bool active() const { return law != FeedbackLaw::none || torque_limit > 0; }
};

// The range of FeedbackSettings::tolerance_factor: at 1e4 a loop from the
// default rtol 1e-9 is at 1e-5, already past the accuracy the lab reports.
inline constexpr double kMinToleranceFactor = 1e-4;
inline constexpr double kMaxToleranceFactor = 1e4;

// Throws std::invalid_argument naming the setting for a bad value.
void validate(const FeedbackSettings& s);

// What a run closed by `loop` integrates at: `run` with rtol and atol times
// the loop's tolerance factor.
IntegratorSettings loop_integrator(const IntegratorSettings& run, const FeedbackSettings& loop);

// The applied torque at one time, and its parts.
struct AppliedTorque {
  Vector5 total = Vector5::Zero();     // after saturation
  Vector5 feedback = Vector5::Zero();  // the controller's correction, before saturation
  std::array<bool, 5> saturated{};
};

// What a closed-loop run's samples say: the feedback's share of the torque,
// sqrt(sum_j int T_fb,j^2) / sqrt(sum_j int T_plan,j^2) over the samples (the
// trapezoid rule), its peak, and the share of samples at the limit per joint.
struct FeedbackSummary {
  double torque_share = 0;
  double peak_feedback = 0;  // N m, max over joints and samples of |T_fb|
  std::array<double, 5> saturated_share{};
  bool saturated() const {
    for (double s : saturated_share) {
      if (s > 0) return true;
    }
    return false;
  }
};

// The closed loop of one run: what WalkerOde asks for the torque, and what
// the simulation tells after each accepted step (the history a delay reads).
class FeedbackLoop {
 public:
  // `controller` is the model the controller believes (the plan's, or the
  // simulated one); `input` is the open-loop torque (plan, sampled, noisy);
  // all three must outlive the loop.
  FeedbackLoop(const FiveLinkModel& controller, const PlannedMotion& plan, const TorqueInput& input,
               const FeedbackSettings& settings);
  ~FeedbackLoop();
  FeedbackLoop(const FeedbackLoop&) = delete;
  FeedbackLoop& operator=(const FeedbackLoop&) = delete;

  const FeedbackSettings& settings() const { return settings_; }
  const PlannedMotion& plan() const { return plan_; }
  // The plan at t, kept for the last 16 t asked (below): within one
  // right-hand side a deviation-coordinate integrator asks for t, the loop
  // for t - delay (the same t without a delay). The reference holds until
  // 16 other times have been asked.
  const KinematicSample& plan_at(double t) const;
  // At t with the current state y = (q, qd): the state measured at
  // t - delay (from the history for a delay; before the start, the start).
  // `trig`, when given, is link_trig of y's angles, used where the measured
  // angles are those (no noise, no delay) rather than computed again.
  AppliedTorque torque(double t, const double* y, const LinkTrig* trig = nullptr) const;
  // Records an accepted state (t increasing) with its derivative;
  // `derivatives_jump` marks a breaking point the interpolant must not span.
  void accept(double t, const double* y, const double* ydot, bool derivatives_jump);
  // Nothing before t will be asked again (the start of the step just
  // accepted): drops the history older than t - delay but two samples.
  void forget_before(double t);

 private:
  struct Sample {
    double t;
    bool derivatives_jump;           // a breaking point: no interpolant spans it
    std::array<double, 10> y, ydot;  // x = (q, qd) and its derivative
  };
  void measured_state(double t, const double* y, Vector5& q, Vector5& qd) const;

  const FiveLinkModel& controller_;
  const PlannedMotion& plan_;
  const TorqueInput& input_;
  FeedbackSettings settings_;
  std::unique_ptr<SampledTorques> angle_noise_, rate_noise_;  // 5 channels each
  std::deque<Sample> history_;
  // What the law derives from the plan at t alone: pd's mass matrix,
  // computed torque's ID_c on the plan.
  struct PlanTerms {
    Matrix5 mass;
    Vector5 plan_torque;
  };
  const PlanTerms& plan_terms(double t) const;
  // The plan and its terms at the last 16 times (integrators/recent_by_time.hpp).
  // A member, not a workspace the caller passes: the loop is already one
  // run's state (its history above), its callers (the walker, the
  // simulation, the deviation ODE) hold it const, and the answers are the
  // ones a new evaluation gives.
  struct PlanEntry {
    KinematicSample sample{};
    bool have_terms = false;
    PlanTerms terms{};
  };
  PlanEntry& plan_entry(double t) const;
  mutable RecentByTime<PlanEntry, 16> plan_memo_;
};

}  // namespace gaitlab
