// The owner of SUNDIALS CVODE objects: context, state vector, dense matrix,
// linear and nonlinear solvers and the CVODE memory, each freed by RAII, for
// the Adams and BDF methods of OdeIntegrator. Move-only; one context per
// integrator, so integrators on different threads share nothing (toolchain
// notes: one SUNContext per thread). Every CVODE return flag is checked in
// one place.
#pragma once

#include <memory>

#include "integrators/ode_integrator.hpp"

namespace gaitlab {

class CvodeIntegrator final : public OdeIntegrator {
 public:
  // settings.method is adams or bdf. Throws std::invalid_argument for
  // settings CVODE refuses (the flag's name in the message),
  // std::runtime_error if SUNDIALS cannot allocate.
  CvodeIntegrator(OdeSystem& system, double t0, std::span<const double> y0,
                  const IntegratorSettings& settings);
  ~CvodeIntegrator() override;
  CvodeIntegrator(CvodeIntegrator&&) noexcept;
  CvodeIntegrator& operator=(CvodeIntegrator&&) noexcept;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  void set_stop_time(double t_stop) override;
  Step advance(double tout) override;  // CV_NORMAL
  Step step(double tout) override;     // CV_ONE_STEP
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
