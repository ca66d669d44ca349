#include "integrators/deviation_ode.hpp"

#include <array>
#include <cmath>

namespace gaitlab {
namespace {

using State = std::array<double, 10>;

// r(t) = (q, qd) of the plan, and r'(t) = (qd, qdd) when asked.
State reference_state(const FeedbackLoop& loop, double t, State* derivative = nullptr) {
  const KinematicSample& p = loop.plan_at(t);
  State r;
  for (int j = 0; j < 5; ++j) {
    r[j] = p.q[j];
    r[5 + j] = p.qd[j];
    if (derivative) {
      (*derivative)[j] = p.qd[j];
      (*derivative)[5 + j] = p.qdd[j];
    }
  }
  return r;
}

}  // namespace

DeviationOde::DeviationOde(OdeSystem& state, const FeedbackLoop& loop)
    : state_(state), loop_(loop) {}

bool DeviationOde::rhs(double t, const double* z, double* zdot) {
  State rdot;
  const State r = reference_state(loop_, t, &rdot);
  State x;
  for (int i = 0; i < 10; ++i) x[i] = z[i] + r[i];
  const bool ok = state_.rhs(t, x.data(), zdot);
  for (int i = 0; i < 10; ++i) zdot[i] -= rdot[i];
  weights_at_ = t;
  return ok;
}

void DeviationOde::jacobian(double t, const double* z, double* column_major) {
  State x;
  to_state(t, z, x.data());
  state_.jacobian(t, x.data(), column_major);  // dz'/dz = df/dx
}

void DeviationOde::roots(double t, const double* z, double* g) {
  State x;
  to_state(t, z, x.data());
  state_.roots(t, x.data(), g);
}

void DeviationOde::error_weights(const double* z, double rtol, double atol, double* w) {
  const State r = reference_state(loop_, weights_at_);
  for (int i = 0; i < 10; ++i) w[i] = 1 / (rtol * std::abs(z[i] + r[i]) + atol);
}

void DeviationOde::to_state(double t, const double* z, double* x) const {
  const State r = reference_state(loop_, t);
  for (int i = 0; i < 10; ++i) x[i] = z[i] + r[i];
}

void DeviationOde::to_deviation(double t, const double* x, double* z) const {
  const State r = reference_state(loop_, t);
  for (int i = 0; i < 10; ++i) z[i] = x[i] - r[i];
}

}  // namespace gaitlab
