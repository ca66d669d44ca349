// What the CVODE owner integrates: y' = f(t, y), optionally with its
// Jacobian and root functions for events. Implementations keep their own
// state; the integrator only calls them.
#pragma once

namespace gaitlab {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;

  virtual int size() const = 0;

  // ydot = f(t, y). Returns false when f cannot be evaluated at y (a
  // non-finite result); CVODE then retries with a smaller step.
  virtual bool rhs(double t, const double* y, double* ydot) = 0;

  // df/dy as a size x size column-major matrix, when has_jacobian().
  virtual bool has_jacobian() const { return false; }
  virtual void jacobian(double /*t*/, const double* /*y*/, double* /*column_major*/) {}

  // Root functions g_i(t, y); CVODE reports crossings in the directions of
  // root_directions() (-1 falling, +1 rising, 0 both).
  virtual int root_count() const { return 0; }
  virtual void roots(double /*t*/, const double* /*y*/, double* /*g*/) {}
  virtual const int* root_directions() const { return nullptr; }

  // The error test's weights w_i for the integrated variable y, when they
  // are not the integrators' own 1 / (rtol |y_i| + atol): a system that
  // integrates a deviation from a reference weighs the error by the state
  // it stands for (integrators/deviation_ode.hpp).
  virtual bool has_error_weights() const { return false; }
  virtual void error_weights(const double* /*y*/, double /*rtol*/, double /*atol*/, double* /*w*/) {
  }
};

}  // namespace gaitlab
