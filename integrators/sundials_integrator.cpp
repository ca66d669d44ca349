#include "integrators/sundials_integrator.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gaitlab {
namespace sundials_handles {

Integration::Integration(const Package& p, OdeSystem& s, double t0, std::span<const double> y0)
    : package(&p), t(t0) {
  system = &s;
  const sunindextype n = s.size();
  if (static_cast<sunindextype>(y0.size()) != n) {
    throw std::invalid_argument("initial state has " + std::to_string(y0.size()) +
                                " entries, the system " + std::to_string(n));
  }
  y = serial_vector(n, context, y0.data());
  interpolant = serial_vector(n, context);
}

void Integration::attach() {
  CallbackState* state = this;  // what every callback's user_data points at
  call(package->set_error_handler, &CallbackState::error_text, state);
  call(package->set_user_data, state);
}

void Integration::configure(const IntegratorSettings& settings) {
  if (system->has_error_weights()) {
    rtol = settings.rtol;
    atol = settings.atol;
    call(package->weight_function, &CallbackState::error_weights);
  } else {
    call(package->scalar_tolerances, settings.rtol, settings.atol);
  }
  call(package->set_max_num_steps, settings.max_steps);
  if (settings.max_step > 0) call(package->set_max_step, settings.max_step);
  if (system->root_count() > 0) {
    call(package->root_init, system->root_count(), &CallbackState::roots);
    if (system->root_directions()) {
      std::vector<int> directions(system->root_directions(),
                                  system->root_directions() + system->root_count());
      call(package->set_root_direction, directions.data());
    }
  }
}

}  // namespace sundials_handles

SundialsIntegrator::SundialsIntegrator(std::unique_ptr<sundials_handles::Integration> integration)
    : integration_(std::move(integration)) {}
SundialsIntegrator::~SundialsIntegrator() = default;
SundialsIntegrator::SundialsIntegrator(SundialsIntegrator&&) noexcept = default;
SundialsIntegrator& SundialsIntegrator::operator=(SundialsIntegrator&&) noexcept = default;

void SundialsIntegrator::set_stop_time(double t_stop) {
  integration_->call(integration_->package->set_stop_time, t_stop);
}

OdeIntegrator::Step SundialsIntegrator::advance(double tout) {
  Step s = step(tout, integration_->package->normal);
  if (s.kind == Step::Kind::stepped) s.kind = Step::Kind::reached;  // success: at tout
  return s;
}

OdeIntegrator::Step SundialsIntegrator::step(double tout) {
  return step(tout, integration_->package->one_step);
}

OdeIntegrator::Step SundialsIntegrator::step(double tout, int task) {
  sundials_handles::Integration& h = *integration_;
  h.begin_call();
  sunrealtype t = h.t;
  const int flag = h.package->evolve.function(h.memory.get(), tout, h.y.get(), &t, task);
  h.t = t;
  h.end_call();
  Step s{sundials_handles::step_kind(flag), t, {}, {}};
  if (s.kind == Step::Kind::root) {
    s.roots.resize(h.system->root_count());
    h.call(h.package->get_root_info, s.roots.data());
  } else if (flag < 0) {
    s.failure = sundials_handles::flag_name(*h.package, flag) +
                (h.last_message.empty() ? "" : ": " + h.last_message);
  }
  return s;
}

void SundialsIntegrator::interpolate(double t, std::span<double> y) const {
  const sundials_handles::Integration& h = *integration_;
  h.call(h.package->get_dky, t, 0, h.interpolant.get());
  const double* v = N_VGetArrayPointer(h.interpolant.get());
  std::copy(v, v + std::min<std::size_t>(y.size(), h.system->size()), y.begin());
}

std::span<const double> SundialsIntegrator::state() const {
  return {N_VGetArrayPointer(integration_->y.get()),
          static_cast<std::size_t>(integration_->system->size())};
}

double SundialsIntegrator::time() const { return integration_->t; }

}  // namespace gaitlab
