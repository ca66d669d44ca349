#include "model/kinematics.hpp"

#include <cmath>

namespace gaitlab {
namespace {

Vector2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }
// d/dt u(a) = a' * unit_normal(a).
Vector2 unit_normal(double angle) { return {-std::sin(angle), std::cos(angle)}; }

}  // namespace

Landmarks landmark_positions(const FiveLinkModel& model, const Vector5& q) {
  const ModelParameters& p = model.parameters();
  Landmarks x;
  x.stance_ankle = Vector2::Zero();
  x.stance_knee = x.stance_ankle + p.L1 * unit(q(kLink1));
  x.hip = x.stance_knee + p.L2 * unit(q(kLink2));
  x.swing_knee = x.hip - p.L3 * unit(q(kLink3));
  x.swing_ankle = x.swing_knee - p.L4 * unit(q(kLink4));
  // The foot is perpendicular to the shank, pointing forward: u(th4 - 90 deg).
  x.swing_toe = x.swing_ankle + p.L5 * Vector2(std::sin(q(kLink4)), -std::cos(q(kLink4)));
  return x;
}

Landmarks landmark_velocities(const FiveLinkModel& model, const Vector5& q, const Vector5& qd) {
  const ModelParameters& p = model.parameters();
  Landmarks v;
  v.stance_ankle = Vector2::Zero();
  v.stance_knee = p.L1 * qd(kLink1) * unit_normal(q(kLink1));
  v.hip = v.stance_knee + p.L2 * qd(kLink2) * unit_normal(q(kLink2));
  v.swing_knee = v.hip - p.L3 * qd(kLink3) * unit_normal(q(kLink3));
  v.swing_ankle = v.swing_knee - p.L4 * qd(kLink4) * unit_normal(q(kLink4));
  v.swing_toe =
      v.swing_ankle + p.L5 * qd(kLink4) * Vector2(std::cos(q(kLink4)), std::sin(q(kLink4)));
  return v;
}

ChainPoint hip_point(const FiveLinkModel& model) {
  const ModelParameters& p = model.parameters();
  return {(Vector5() << p.L1, p.L2, 0, 0, 0).finished()};
}

ChainPoint swing_ankle_point(const FiveLinkModel& model) {
  const ModelParameters& p = model.parameters();
  return {(Vector5() << p.L1, p.L2, -p.L3, -p.L4, 0).finished()};
}

Vector2 position(const ChainPoint& point, const LinkTrig& t) {
  return {point.lever.dot(t.cos_q), point.lever.dot(t.sin_q)};
}

Vector2 position(const ChainPoint& point, const Vector5& q) {
  return position(point, link_trig(q));
}

Eigen::Matrix<double, 2, 5> jacobian(const ChainPoint& point, const LinkTrig& t) {
  Eigen::Matrix<double, 2, 5> J;
  J.row(0) = -point.lever.cwiseProduct(t.sin_q).transpose();
  J.row(1) = point.lever.cwiseProduct(t.cos_q).transpose();
  return J;
}

Eigen::Matrix<double, 2, 5> jacobian(const ChainPoint& point, const Vector5& q) {
  return jacobian(point, link_trig(q));
}

Eigen::Matrix<double, 2, 5> velocity_angle_derivative(const ChainPoint& point, const Vector5& q,
                                                      const Vector5& qd) {
  // d/dth of lever thd u'(th) is -lever thd u(th).
  Eigen::Matrix<double, 2, 5> D;
  for (Eigen::Index j = 0; j < 5; ++j) D.col(j) = -point.lever(j) * qd(j) * unit(q(j));
  return D;
}

BodyPoints com_positions(const FiveLinkModel& model, const Vector5& q) {
  Eigen::Matrix<double, 2, 5> u;
  for (Eigen::Index j = 0; j < 5; ++j) u.col(j) = unit(q(j));
  return u * model.com_levers().transpose();
}

BodyPoints com_velocities(const FiveLinkModel& model, const Vector5& q, const Vector5& qd) {
  Eigen::Matrix<double, 2, 5> du;
  for (Eigen::Index j = 0; j < 5; ++j) du.col(j) = qd(j) * unit_normal(q(j));
  return du * model.com_levers().transpose();
}

Vector2 body_com(const FiveLinkModel& model, const Vector5& q) {
  return com_positions(model, q) * model.masses() / model.total_mass();
}

Vector2 body_com_velocity(const FiveLinkModel& model, const Vector5& q, const Vector5& qd) {
  return com_velocities(model, q, qd) * model.masses() / model.total_mass();
}

GaitMeasures gait_measures(const FiveLinkModel& model, const Vector5& q) {
  const Landmarks x = landmark_positions(model, q);
  return {x.hip.x(), x.swing_ankle.x() - x.stance_ankle.x(), x.swing_ankle.y(), x.swing_toe.y()};
}

double kinetic_energy(const FiveLinkModel& model, const Vector5& q, const Vector5& qd) {
  const BodyPoints v = com_velocities(model, q, qd);
  return 0.5 *
         (v.colwise().squaredNorm().dot(model.masses()) + qd.cwiseAbs2().dot(model.inertias()));
}

double potential_energy(const FiveLinkModel& model, const Vector5& q) {
  return model.parameters().g * com_positions(model, q).row(1).dot(model.masses());
}

Vector5 actuator_rates(const Vector5& qd) {
  // Each actuator turns its second body relative to its first
  // (spec: T1 ground->1, T2 1->2, T6 2->6, T3 6->3, T4 3->4).
  Vector5 rate;
  rate(kLink1) = qd(kLink1);
  rate(kLink2) = qd(kLink2) - qd(kLink1);
  rate(kLink6) = qd(kLink6) - qd(kLink2);
  rate(kLink3) = qd(kLink3) - qd(kLink6);
  rate(kLink4) = qd(kLink4) - qd(kLink3);
  return rate;
}

Vector5 actuator_powers(const Vector5& qd, const Vector5& torques) {
  return torques.cwiseProduct(actuator_rates(qd));
}

}  // namespace gaitlab
