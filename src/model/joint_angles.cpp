#include "model/joint_angles.hpp"

#include <numbers>

namespace gaitlab {
namespace {

constexpr double kUpright = std::numbers::pi / 2;

}  // namespace

Vector5 joint_rates(const Vector5& qd) {
  Vector5 r;
  r[kStanceAnkle] = qd[kLink1];
  r[kStanceKnee] = qd[kLink2] - qd[kLink1];
  r[kStanceHip] = qd[kLink6] - qd[kLink2];
  r[kSwingHip] = qd[kLink3] - qd[kLink6];
  r[kSwingKnee] = qd[kLink4] - qd[kLink3];
  return r;
}

Vector5 absolute_rates(const Vector5& r) {
  Vector5 qd;
  qd[kLink1] = r[kStanceAnkle];
  qd[kLink2] = qd[kLink1] + r[kStanceKnee];
  qd[kLink6] = qd[kLink2] + r[kStanceHip];
  qd[kLink3] = qd[kLink6] + r[kSwingHip];
  qd[kLink4] = qd[kLink3] + r[kSwingKnee];
  return qd;
}

Vector5 joint_angles(const Vector5& q) {
  Vector5 phi = joint_rates(q);
  phi[kStanceAnkle] = q[kLink1] - kUpright;
  return phi;
}

Vector5 absolute_angles(const Vector5& phi) {
  Vector5 shifted = phi;
  shifted[kStanceAnkle] = phi[kStanceAnkle] + kUpright;
  return absolute_rates(shifted);
}

Vector5 chain_torques(const Vector5& torques) {
  Vector5 c;
  for (Eigen::Index j = 0; j < 5; ++j) c[j] = torques[kChainTorque[j]];
  return c;
}

Vector5 torques_from_chain(const Vector5& chain) {
  Vector5 t;
  for (Eigen::Index j = 0; j < 5; ++j) t[kChainTorque[j]] = chain[j];
  return t;
}

}  // namespace gaitlab
