// What CvodeIntegrator and ErkIntegrator share, written once over a
// sundials_handles::Package: the handles both own (context, state vector,
// interpolant, memory), the settings both packages take (error handler,
// tolerances, step limits, roots), and OdeIntegrator's stepping, root
// reports, dense output and state. Each integrator keeps its own package's
// creation and method settings. Internal to integrators/.
#pragma once

#include <memory>
#include <span>
#include <sundials/sundials_context.hpp>

#include "integrators/ode_integrator.hpp"
#include "integrators/sundials_handles.hpp"

namespace gaitlab {
namespace sundials_handles {

// One integration's handles and what its callbacks reach (user_data).
// Construct, create `memory` with the package, then attach() and
// configure(); a derived struct adds the package's own handles (and frees
// `memory` first in its destructor when the memory uses them).
struct Integration : CallbackState {
  // Throws std::invalid_argument when y0 is not the system's size.
  Integration(const Package& package, OdeSystem& system, double t0, std::span<const double> y0);
  virtual ~Integration() = default;
  Integration(const Integration&) = delete;
  Integration& operator=(const Integration&) = delete;

  // A negative flag from `call` throws, naming the flag and the
  // integrator's last error text (sundials_handles::check).
  void check(int flag, const char* call) const {
    sundials_handles::check(*package, flag, call, last_message);
  }
  // Calls `c` on the memory and checks its flag.
  template <typename... Args, typename... Values>
  void call(const Call<Args...>& c, Values&&... values) const {
    check(c.function(memory.get(), std::forward<Values>(values)...), c.name);
  }
  // The error handler and user_data: this state.
  void attach();
  // Tolerances (the system's error weights when it has them), step limits
  // and the system's roots with their directions.
  void configure(const IntegratorSettings& settings);

  const Package* package;
  // Declaration order is destruction order reversed: the memory goes first,
  // the context last.
  sundials::Context context;
  Vector y;
  Vector interpolant;  // interpolate()'s output
  Memory memory;
  double t = 0;
};

}  // namespace sundials_handles

// OdeIntegrator on an Integration; move-only, one context per integrator,
// so integrators on different threads share nothing.
class SundialsIntegrator : public OdeIntegrator {
 public:
  ~SundialsIntegrator() override;
  SundialsIntegrator(SundialsIntegrator&&) noexcept;
  SundialsIntegrator& operator=(SundialsIntegrator&&) noexcept;
  SundialsIntegrator(const SundialsIntegrator&) = delete;
  SundialsIntegrator& operator=(const SundialsIntegrator&) = delete;

  void set_stop_time(double t_stop) final;
  Step advance(double tout) final;  // the package's normal task
  Step step(double tout) final;     // its one-step task
  void interpolate(double t, std::span<double> y) const final;
  std::span<const double> state() const final;
  double time() const final;

 protected:
  explicit SundialsIntegrator(std::unique_ptr<sundials_handles::Integration> integration);
  const sundials_handles::Integration& integration() const { return *integration_; }

 private:
  Step step(double tout, int task);

  std::unique_ptr<sundials_handles::Integration> integration_;
};

}  // namespace gaitlab
