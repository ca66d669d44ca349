// The owner of a SUNDIALS ARKODE ERKStep integrator (explicit Runge-Kutta
// with an embedded error estimate, a table of OdeIntegrator's choosing): what
// every SUNDIALS integrator owns (integrators/sundials_integrator.hpp), with
// ERKStep's table and interpolant. Move-only, one context per integrator;
// every ARKODE return flag is checked in one place (sundials_handles::check).
#pragma once

#include "integrators/sundials_integrator.hpp"

namespace gaitlab {

class ErkIntegrator final : public SundialsIntegrator {
 public:
  // settings.method is erk; settings.table picks the Butcher table, and the
  // dense output is ARKODE's Hermite interpolant of the highest degree (5).
  // Throws std::invalid_argument for settings ARKODE refuses (the flag's name
  // in the message), std::runtime_error if SUNDIALS cannot allocate.
  ErkIntegrator(OdeSystem& system, double t0, std::span<const double> y0,
                const IntegratorSettings& settings);

  IntegratorStats stats() const override;
};

}  // namespace gaitlab
