// The owner of a SUNDIALS ARKODE ERKStep integrator (explicit Runge-Kutta
// with an embedded error estimate, a table of OdeIntegrator's choosing):
// context, state vectors and the ARKODE memory, freed by RAII. Move-only, one
// context per integrator; every ARKODE return flag is checked in one place.
#pragma once

#include <memory>

#include "integrators/ode_integrator.hpp"

namespace gaitlab {

class ErkIntegrator final : public OdeIntegrator {
 public:
  // settings.method is erk; settings.table picks the Butcher table, and the
  // dense output is ARKODE's Hermite interpolant of the highest degree (5).
  // Throws std::invalid_argument for settings ARKODE refuses (the flag's name
  // in the message), std::runtime_error if SUNDIALS cannot allocate.
  ErkIntegrator(OdeSystem& system, double t0, std::span<const double> y0,
                const IntegratorSettings& settings);
  ~ErkIntegrator() override;
  ErkIntegrator(ErkIntegrator&&) noexcept;
  ErkIntegrator& operator=(ErkIntegrator&&) noexcept;
  ErkIntegrator(const ErkIntegrator&) = delete;
  ErkIntegrator& operator=(const ErkIntegrator&) = delete;

  void set_stop_time(double t_stop) override;
  Step advance(double tout) override;  // ARK_NORMAL
  Step step(double tout) override;     // ARK_ONE_STEP
  void interpolate(double t, std::span<double> y) const override;
  std::span<const double> state() const override;
  double time() const override;
  IntegratorStats stats() const override;

 private:
  Step step(double tout, int task);

  struct Handles;
  std::unique_ptr<Handles> handles_;
};

}  // namespace gaitlab
