// The owner of SUNDIALS CVODE objects for the Adams and BDF methods of
// OdeIntegrator: beside what every SUNDIALS integrator owns
// (integrators/sundials_integrator.hpp), the dense matrix and the linear or
// nonlinear solver its iteration needs, each freed by RAII. Move-only; one
// context per integrator, so integrators on different threads share nothing
// (toolchain notes: one SUNContext per thread). Every CVODE return flag is
// checked in one place (sundials_handles::check).
#pragma once

#include "integrators/sundials_integrator.hpp"

namespace gaitlab {

class CvodeIntegrator final : public SundialsIntegrator {
 public:
  // settings.method is adams or bdf. Throws std::invalid_argument for
  // settings CVODE refuses (the flag's name in the message),
  // std::runtime_error if SUNDIALS cannot allocate.
  CvodeIntegrator(OdeSystem& system, double t0, std::span<const double> y0,
                  const IntegratorSettings& settings);

  IntegratorStats stats() const override;
};

}  // namespace gaitlab
