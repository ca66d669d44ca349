// The five-link model's forward dynamics as an ODE for CVODE, y = (q, qd),
// driven by a torque input, with root functions for every constraint
// violation a replay should report (foot scuff, knee hyperextension, trunk
// tilt, fall, and the stance foot's contact: heel rise, toe lift, lift-off,
// slip).
#pragma once

#include <string>
#include <vector>
#include "model/units.hpp"

#include "integrators/feedback.hpp"
#include "integrators/ode_system.hpp"
#include "integrators/torque_input.hpp"
#include "model/five_link_model.hpp"
#include "model/link_trig.hpp"

namespace gaitlab {

enum class EventKind {
  ankle_scuff,                 // swing ankle below the ground (Y1 < -scuff_depth)
  toe_scuff,                   // swing toe below the ground (with toe checks on)
  stance_knee_hyperextension,  // th2 < th1 - hyperextension
  swing_knee_hyperextension,   // th3 < th4 - hyperextension
  trunk_tilt,                  // |th6 - 90 deg| > trunk_tilt
  fall,                        // hip height < fall_height
  touchdown,                   // the planned touchdown time reached (end of the run)
  // The stance foot (model/ground_reaction.hpp), each beyond a margin:
  heel_rise,  // centre of pressure beyond the toe: the foot would roll onto its toes
  toe_lift,   // centre of pressure behind the heel: the foot would roll back on its heel
  lift_off,   // Fy below lift_off_force: the ground would have to pull
  slip,       // |Fx| > (mu + friction_margin) Fy: friction cannot hold the foot
  // A swing-foot scuff within early_touchdown_window of a planned touchdown:
  // the step ends a little early, its own outcome (not a violation).
  early_touchdown,
};
std::string event_name(EventKind kind);
EventKind parse_event_kind(const std::string& name);

struct EventSettings {
  // Thresholds beyond the constraint itself, so that a plan that touches a
  // constraint (an active one) does not fire on roundoff; docs/direct.md.
  double scuff_depth = 1e-3;             // m
  bool toe = false;                      // check the swing toe too
  double hyperextension = radians(1.0);  // rad
  double trunk_tilt = radians(10.0);     // rad
  double fall_height = 0.5;              // m, hip height
  // The stance foot's contact events (docs/direct.md, "Contact events"):
  // the foot's geometry and mu are the model's (heel0, L0, mu).
  bool contact = true;
  double pressure_margin = 0.01;  // m beyond the heel or the toe
  double friction_margin = 0.05;  // above the model's mu
  double lift_off_force = 0.0;    // body weights: lift-off where Fy falls below
  // A scuff in the last fraction of a planned step is an early touchdown.
  double early_touchdown_window = 0.05;
  // Events that end the run; the others are recorded and the run continues.
  std::vector<EventKind> stop_on{EventKind::fall};
};

// The walker's ODE. y = (q, qd) in q order; 10 states.
class WalkerOde final : public OdeSystem {
 public:
  // With `feedback`, the torque is the loop's (input plus correction), which
  // depends on the state: the analytic Jacobian then does not hold.
  WalkerOde(const FiveLinkModel& model, const TorqueInput& input, const EventSettings& events,
            const FeedbackLoop* feedback = nullptr);

  int size() const override { return 10; }
  bool rhs(double t, const double* y, double* ydot) override;
  bool has_jacobian() const override { return feedback_ == nullptr; }
  // dqdd/dq = -M^-1 dQ/dq and dqdd/dqd = -M^-1 dQ/dqd at the current qdd, from
  // the inverse dynamics' derivatives (open loop: T does not depend on y).
  void jacobian(double t, const double* y, double* column_major) override;
  int root_count() const override { return static_cast<int>(root_kinds_.size()); }
  void roots(double t, const double* y, double* g) override;
  const int* root_directions() const override { return directions_.data(); }

  EventKind root_kind(int i) const { return root_kinds_[i]; }

 private:
  static Vector5 angles(const double* y) { return Eigen::Map<const Vector5>(y); }
  // The torque applied at (t, y); `trig` is link_trig of y's angles.
  Vector5 torque(double t, const double* y, const LinkTrig& trig) const {
    return feedback_ ? feedback_->torque(t, y, &trig).total : input_.torque(t);
  }

  const FiveLinkModel& model_;
  const TorqueInput& input_;
  EventSettings events_;
  const FeedbackLoop* feedback_;
  std::vector<EventKind> root_kinds_;  // trunk tilt and slip have two roots each
  std::vector<int> directions_;
  // The right-hand side, its Jacobian and the event check ask for one state
  // several times in a row (a step's end is the next step's first stage).
  // SUNDIALS reaches this object through user_data, one per integration, so
  // the workspace lives here.
  LinkTrigMemo trig_;
};

}  // namespace gaitlab
