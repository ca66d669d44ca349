#include "model/five_link_model.hpp"

namespace gaitlab {

FiveLinkModel::FiveLinkModel() : FiveLinkModel(ModelParameters{}) {}

FiveLinkModel::FiveLinkModel(const ModelParameters& p) : parameters_(p) {
  validate(p);
  // Rows: bodies 1, 2, 3, 4, 6; columns: th1, th2, th3, th4, th6. Signs from
  // the spec's chain: up the stance leg (+), down the swing leg (-).
  com_levers_.setZero();
  com_levers_.row(kLink1) << p.D1, 0, 0, 0, 0;
  com_levers_.row(kLink2) << p.L1, p.D2, 0, 0, 0;
  com_levers_.row(kLink3) << p.L1, p.L2, -p.D3, 0, 0;
  com_levers_.row(kLink4) << p.L1, p.L2, -p.L3, -p.D4, 0;
  com_levers_.row(kLink6) << p.L1, p.L2, 0, 0, p.D6;

  masses_ << p.M1, p.M2, p.M3, p.M4, p.M6;
  inertias_ << p.I1, p.I2, p.I3, p.I4, p.I6;
  total_mass_ = masses_.sum();

  // KE = 1/2 sum_b m_b |c_b'|^2 + 1/2 I_b th_b'^2 with
  // c_b' = sum_j a_bj th_j' u'(th_j) and u'(a).u'(b) = cos(a - b).
  inertia_coupling_ = com_levers_.transpose() * masses_.asDiagonal() * com_levers_;
  inertia_coupling_.diagonal() += inertias_;
  // V = g sum_b m_b c_b.y = sum_j (g sum_b m_b a_bj) sin th_j.
  gravity_moments_ = p.g * (com_levers_.transpose() * masses_);
  mass_levers_ = com_levers_.transpose() * masses_;
}

}  // namespace gaitlab
