#include "integrators/walker_ode.hpp"

#include <Eigen/Cholesky>
#include <numbers>
#include <stdexcept>

#include "model/dynamics.hpp"
#include "model/ground_reaction.hpp"
#include "model/link_trig.hpp"
#include "util/named_values.hpp"

namespace gaitlab {
namespace {

constexpr Named<EventKind> kEvents[] = {
    {EventKind::ankle_scuff, "ankle_scuff"},
    {EventKind::toe_scuff, "toe_scuff"},
    {EventKind::stance_knee_hyperextension, "stance_knee_hyperextension"},
    {EventKind::swing_knee_hyperextension, "swing_knee_hyperextension"},
    {EventKind::trunk_tilt, "trunk_tilt"},
    {EventKind::fall, "fall"},
    {EventKind::touchdown, "touchdown"},
    {EventKind::heel_rise, "heel_rise"},
    {EventKind::toe_lift, "toe_lift"},
    {EventKind::lift_off, "lift_off"},
    {EventKind::slip, "slip"},
    {EventKind::early_touchdown, "early_touchdown"}};

Vector5 rates(const double* y) { return Eigen::Map<const Vector5>(y + 5); }

}  // namespace

std::string event_name(EventKind kind) { return name_of(kEvents, kind); }
EventKind parse_event_kind(const std::string& name) { return parse_named(kEvents, name, "event"); }

WalkerOde::WalkerOde(const FiveLinkModel& model, const TorqueInput& input,
                     const EventSettings& events, const FeedbackLoop* feedback)
    : model_(model), input_(input), events_(events), feedback_(feedback) {
  // Every root function falls through zero when its violation begins.
  root_kinds_ = {EventKind::ankle_scuff};
  if (events_.toe) root_kinds_.push_back(EventKind::toe_scuff);
  root_kinds_.insert(root_kinds_.end(),
                     {EventKind::stance_knee_hyperextension, EventKind::swing_knee_hyperextension,
                      EventKind::trunk_tilt, EventKind::trunk_tilt, EventKind::fall});
  if (events_.contact) {
    root_kinds_.insert(root_kinds_.end(), {EventKind::heel_rise, EventKind::toe_lift,
                                           EventKind::lift_off, EventKind::slip, EventKind::slip});
  }
  directions_.assign(root_kinds_.size(), -1);
}

bool WalkerOde::rhs(double t, const double* y, double* ydot) {
  const LinkTrig& trig = trig_(angles(y));
  const Vector5 qd = rates(y);
  const Vector5 qdd = forward_dynamics(model_, trig, qd, torque(t, y, trig));
  Eigen::Map<Vector5> velocity(ydot), acceleration(ydot + 5);
  velocity = qd;
  acceleration = qdd;
  return qdd.allFinite();
}

void WalkerOde::jacobian(double t, const double* y, double* column_major) {
  const LinkTrig& trig = trig_(angles(y));
  const Vector5 qd = rates(y);
  const Vector5 qdd = forward_dynamics(model_, trig, qd, input_.torque(t));
  const InverseDynamicsDerivatives d = inverse_dynamics_derivatives(model_, trig, qd, qdd);
  // Q(q, qd, qdd(q, qd)) = Q(T) is constant in y, so M dqdd/dy = -dQ/dy.
  const Eigen::LLT<Matrix5> M(d.d_accelerations);
  Eigen::Map<Eigen::Matrix<double, 10, 10>> J(column_major);
  J.setZero();
  J.block<5, 5>(0, 5).setIdentity();
  J.block<5, 5>(5, 0) = -M.solve(d.d_angles);
  J.block<5, 5>(5, 5) = -M.solve(d.d_rates);
}

void WalkerOde::roots(double time, const double* y, double* g) {
  const Vector5 q = angles(y);
  // Heights straight from the chain (spec: H = K1 + L2 u(th2), A2 = K2 - L4 u(th4)).
  const ModelParameters& p = model_.parameters();
  const LinkTrig& t = trig_(q);
  const double hip = p.L1 * t.sin_q(kLink1) + p.L2 * t.sin_q(kLink2);
  const double ankle = hip - p.L3 * t.sin_q(kLink3) - p.L4 * t.sin_q(kLink4);
  constexpr double upright = std::numbers::pi / 2;
  int i = 0;
  g[i++] = ankle + events_.scuff_depth;
  if (events_.toe) g[i++] = ankle - p.L5 * t.cos_q(kLink4) + events_.scuff_depth;
  g[i++] = q(kLink2) - q(kLink1) + events_.hyperextension;
  g[i++] = q(kLink3) - q(kLink4) + events_.hyperextension;
  g[i++] = upright + events_.trunk_tilt - q(kLink6);    // tilting back
  g[i++] = q(kLink6) - (upright - events_.trunk_tilt);  // tilting forward
  g[i++] = hip - events_.fall_height;
  if (!events_.contact) return;
  // The stance foot's load at this state: the applied T1 and the ground's
  // force from the accelerations it produces (ground_reaction.hpp), each
  // row without a division by Fy.
  const Vector5 qd = rates(y), T = torque(time, y, t);
  const FootLoad load =
      stance_foot_load(model_, t, qd, forward_dynamics(model_, t, qd, T), T(kLink1));
  const FootGeometry foot = stance_foot(p);
  const double Fx = load.force.x(), Fy = load.force.y(), T1 = load.ankle_torque;
  const double friction = p.mu + events_.friction_margin;
  g[i++] = (foot.toe + events_.pressure_margin) * Fy - T1;
  g[i++] = T1 + (foot.heel + events_.pressure_margin) * Fy;
  g[i++] = Fy - events_.lift_off_force * model_.total_mass() * p.g;
  g[i++] = friction * Fy - Fx;
  g[i++] = friction * Fy + Fx;
}

}  // namespace gaitlab
