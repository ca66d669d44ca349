#include "model/ground_reaction.hpp"

#include <cmath>

#include "model/dynamics.hpp"

namespace gaitlab {

FootGeometry stance_foot(const ModelParameters& p) { return {p.heel0, p.L0}; }
FootGeometry swing_foot(const ModelParameters& p) { return {p.heel5, p.L5}; }

Vector2 ground_force(const FiveLinkModel& model, const LinkTrig& t, const Vector5& qd,
                     const Vector5& qdd) {
  const Vector5& lever = model.mass_levers();
  const Vector5 w2 = qd.cwiseAbs2();
  const double Fx = lever.dot(-t.sin_q.cwiseProduct(qdd) - t.cos_q.cwiseProduct(w2));
  const double Fy = lever.dot(t.cos_q.cwiseProduct(qdd) - t.sin_q.cwiseProduct(w2)) +
                    model.total_mass() * model.parameters().g;
  return {Fx, Fy};
}

Vector2 ground_force(const FiveLinkModel& model, const Vector5& q, const Vector5& qd,
                     const Vector5& qdd) {
  return ground_force(model, link_trig(q), qd, qdd);
}

GroundForceDerivatives ground_force_derivatives(const FiveLinkModel& model, const LinkTrig& t,
                                                const Vector5& qd, const Vector5& qdd) {
  GroundForceDerivatives d;
  d.force = ground_force(model, t, qd, qdd);
  const Vector5& lever = model.mass_levers();
  const Vector5 w2 = qd.cwiseAbs2();
  // The derivatives of the sums of ground_force(), term by term.
  d.d_angles.row(0) = lever.cwiseProduct(-t.cos_q.cwiseProduct(qdd) + t.sin_q.cwiseProduct(w2));
  d.d_angles.row(1) = lever.cwiseProduct(-t.sin_q.cwiseProduct(qdd) - t.cos_q.cwiseProduct(w2));
  d.d_rates.row(0) = -2.0 * lever.cwiseProduct(t.cos_q).cwiseProduct(qd);
  d.d_rates.row(1) = -2.0 * lever.cwiseProduct(t.sin_q).cwiseProduct(qd);
  d.d_accelerations.row(0) = -lever.cwiseProduct(t.sin_q);
  d.d_accelerations.row(1) = lever.cwiseProduct(t.cos_q);
  return d;
}

double FootLoad::friction_needed() const { return std::abs(force.x()) / force.y(); }

FootLoad stance_foot_load(const FiveLinkModel& model, const Vector5& q, const Vector5& qd,
                          const Vector5& qdd) {
  const LinkTrig trig = link_trig(q);
  return stance_foot_load(model, trig, qd, qdd, inverse_dynamics(model, trig, qd, qdd)(kLink1));
}

FootLoad stance_foot_load(const FiveLinkModel& model, const LinkTrig& trig, const Vector5& qd,
                          const Vector5& qdd, double ankle_torque) {
  return {ground_force(model, trig, qd, qdd), ankle_torque};
}

ContactLimits stance_contact_limits(const FiveLinkModel& model, double min_normal_force_bw) {
  const ModelParameters& p = model.parameters();
  const double weight = model.total_mass() * p.g;
  return {stance_foot(p), p.mu, min_normal_force_bw * weight, weight};
}

namespace {

// The sole's middle and half-length.
double middle(const FootGeometry& f) { return 0.5 * (f.toe - f.heel); }
double half_length(const FootGeometry& f) { return 0.5 * (f.toe + f.heel); }

}  // namespace

ContactConstraints contact_constraints(const ContactLimits& c, const FootLoad& load) {
  const double Fx = load.force.x(), Fy = load.force.y(), T = load.ankle_torque;
  const double W = c.weight, h = half_length(c.foot), moment = W * h;
  const double offset = T - middle(c.foot) * Fy;
  ContactConstraints g;
  g[kNormalForce] = (c.min_normal_force - Fy) / W;
  g[kPressure] = (offset * offset - h * h * Fy * Fy) / (moment * moment);
  g[kFriction] = (Fx * Fx - c.mu * c.mu * Fy * Fy) / (W * W);
  return g;
}

Eigen::Matrix<double, kContactRows, 3> contact_constraint_jacobian(const ContactLimits& c,
                                                                   const FootLoad& load) {
  const double Fx = load.force.x(), Fy = load.force.y(), T = load.ankle_torque;
  const double W = c.weight, h = half_length(c.foot), m = middle(c.foot), moment = W * h;
  const double offset = T - m * Fy;
  Eigen::Matrix<double, kContactRows, 3> J;
  // Columns: Fx, Fy, T1.
  J.row(kNormalForce) << 0, -1 / W, 0;
  J.row(kPressure) << 0, (-2 * m * offset - 2 * h * h * Fy) / (moment * moment),
      2 * offset / (moment * moment);
  J.row(kFriction) << 2 * Fx / (W * W), -2 * c.mu * c.mu * Fy / (W * W), 0;
  return J;
}

}  // namespace gaitlab
