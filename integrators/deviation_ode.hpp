// The walker integrated in deviation coordinates: z = x - r(t), with r the
// plan's state (q, qd)(t), so that the integrator sees only how far the run
// is from the plan (docs/feedback.md, "Integrating the deviation").
//   z' = f(t, z + r(t)) - r'(t)
// A tracking loop makes the state's equation stiff in the loop's frequency
// w: an explicit step that integrates x must resolve terms of order w^k
// times the plan's motion, however close the run stays to the plan, and
// its steps grow with w. Along z those terms multiply the deviation alone,
// which the loop keeps small (a noisy input's own transients remain: they
// are the solution's, docs/feedback.md). The error test still weighs the state:
// w_i = 1 / (rtol |z_i + r_i| + atol), so a tolerance means what it means
// for x. Roots and the Jacobian are the wrapped system's at x.
#pragma once

#include "integrators/feedback.hpp"
#include "integrators/ode_system.hpp"

namespace gaitlab {

class DeviationOde final : public OdeSystem {
 public:
  // `state` is the 10-state (q, qd) system, r the plan of `loop` (whose
  // cache of the plan's samples both share); both must outlive this.
  DeviationOde(OdeSystem& state, const FeedbackLoop& loop);

  int size() const override { return 10; }
  bool rhs(double t, const double* z, double* zdot) override;
  bool has_jacobian() const override { return state_.has_jacobian(); }
  void jacobian(double t, const double* z, double* column_major) override;
  int root_count() const override { return state_.root_count(); }
  void roots(double t, const double* z, double* g) override;
  const int* root_directions() const override { return state_.root_directions(); }
  bool has_error_weights() const override { return true; }
  // At the reference of the latest right-hand side (the error test's
  // weights are a scale, and r moves little within a step).
  void error_weights(const double* z, double rtol, double atol, double* w) override;

  // x = z + r(t) and back, 10 values each (in place allowed).
  void to_state(double t, const double* z, double* x) const;
  void to_deviation(double t, const double* x, double* z) const;

 private:
  OdeSystem& state_;
  const FeedbackLoop& loop_;
  double weights_at_ = 0;  // the time of the latest right-hand side
};

}  // namespace gaitlab
