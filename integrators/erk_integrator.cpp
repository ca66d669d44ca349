#include "integrators/erk_integrator.hpp"

#include <arkode/arkode_erkstep.h>
#include <sundials/sundials_config.h>

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <sundials/sundials_context.hpp>
#include <utility>

#include "integrators/sundials_handles.hpp"

static_assert(SUNDIALS_VERSION_MAJOR == 6, "integrators/ is written against the SUNDIALS 6 API");

namespace gaitlab {
namespace {

// ERKStepGetReturnFlagName returns a malloc'ed string the caller must free.
std::string flag_name(int flag) {
  const std::unique_ptr<char, decltype(&std::free)> name(ERKStepGetReturnFlagName(flag),
                                                         &std::free);
  return name ? std::string(name.get()) : "flag " + std::to_string(flag);
}

struct ErkMemoryDeleter {
  void operator()(void* mem) const { ERKStepFree(&mem); }
};

ARKODE_ERKTableID table_id(ErkTable t) {
  switch (t) {
    case ErkTable::fehlberg_13_7_8:
      return ARKODE_FEHLBERG_13_7_8;
    case ErkTable::dormand_prince_7_4_5:
      return ARKODE_DORMAND_PRINCE_7_4_5;
    case ErkTable::verner_8_5_6:
      return ARKODE_VERNER_8_5_6;
  }
  throw std::invalid_argument("unknown ERK table");
}

}  // namespace

struct ErkIntegrator::Handles : sundials_handles::CallbackState {
  // Declaration order is destruction order reversed: the ARKODE memory goes
  // first, the context last.
  sundials::Context context;
  sundials_handles::Vector y;
  sundials_handles::Vector interpolant;  // interpolate()'s output
  std::unique_ptr<void, ErkMemoryDeleter> memory;

  double t = 0;

  void check(int flag, const char* call) const {
    if (flag < 0) {
      throw std::invalid_argument(std::string(call) + " failed: " + flag_name(flag) +
                                  (last_message.empty() ? "" : " (" + last_message + ")"));
    }
  }
};

ErkIntegrator::ErkIntegrator(OdeSystem& system, double t0, std::span<const double> y0,
                             const IntegratorSettings& settings)
    : handles_(std::make_unique<Handles>()) {
  using namespace sundials_handles;
  if (settings.method != OdeMethod::erk) {
    throw std::invalid_argument("ERKStep integrates erk, not " + ode_method_name(settings.method));
  }
  Handles& h = *handles_;
  h.system = &system;
  h.t = t0;
  const sunindextype n = system.size();
  if (static_cast<sunindextype>(y0.size()) != n) {
    throw std::invalid_argument("initial state has " + std::to_string(y0.size()) +
                                " entries, the system " + std::to_string(n));
  }
  h.y = serial_vector(n, h.context, y0.data());
  h.interpolant = serial_vector(n, h.context);
  h.memory = owned<ErkMemoryDeleter>(ERKStepCreate(&CallbackState::rhs, t0, h.y.get(), h.context),
                                     "the ERKStep memory");
  void* mem = h.memory.get();
  CallbackState* state = &h;  // what every callback's user_data points at
  h.check(ERKStepSetErrHandlerFn(mem, &CallbackState::error_text, state), "ERKStepSetErrHandlerFn");
  h.check(ERKStepSetUserData(mem, state), "ERKStepSetUserData");
  h.check(ERKStepSetTableNum(mem, table_id(settings.table)), "ERKStepSetTableNum");
  if (system.has_error_weights()) {
    h.rtol = settings.rtol;
    h.atol = settings.atol;
    h.check(ERKStepWFtolerances(mem, &CallbackState::error_weights), "ERKStepWFtolerances");
  } else {
    h.check(ERKStepSStolerances(mem, settings.rtol, settings.atol), "ERKStepSStolerances");
  }
  h.check(ERKStepSetMaxNumSteps(mem, settings.max_steps), "ERKStepSetMaxNumSteps");
  if (settings.max_step > 0) {
    h.check(ERKStepSetMaxStep(mem, settings.max_step), "ERKStepSetMaxStep");
  }
  // Outputs and event times between steps come from this interpolant, so it
  // must not be the weak link: the highest degree ARKODE offers.
  h.check(ERKStepSetInterpolantDegree(mem, ARK_INTERP_MAX_DEGREE), "ERKStepSetInterpolantDegree");
  if (system.root_count() > 0) {
    h.check(ERKStepRootInit(mem, system.root_count(), &CallbackState::roots), "ERKStepRootInit");
    if (system.root_directions()) {
      std::vector<int> directions(system.root_directions(),
                                  system.root_directions() + system.root_count());
      h.check(ERKStepSetRootDirection(mem, directions.data()), "ERKStepSetRootDirection");
    }
    h.check(ERKStepSetNoInactiveRootWarn(mem), "ERKStepSetNoInactiveRootWarn");
  }
}

ErkIntegrator::~ErkIntegrator() = default;
ErkIntegrator::ErkIntegrator(ErkIntegrator&&) noexcept = default;
ErkIntegrator& ErkIntegrator::operator=(ErkIntegrator&&) noexcept = default;

void ErkIntegrator::set_stop_time(double t_stop) {
  handles_->check(ERKStepSetStopTime(handles_->memory.get(), t_stop), "ERKStepSetStopTime");
}

OdeIntegrator::Step ErkIntegrator::advance(double tout) {
  Step s = step(tout, ARK_NORMAL);
  if (s.kind == Step::Kind::stepped) s.kind = Step::Kind::reached;  // ARK_SUCCESS: at tout
  return s;
}

OdeIntegrator::Step ErkIntegrator::step(double tout) { return step(tout, ARK_ONE_STEP); }

OdeIntegrator::Step ErkIntegrator::step(double tout, int task) {
  Handles& h = *handles_;
  h.begin_call();
  sunrealtype t = h.t;
  const int flag = ERKStepEvolve(h.memory.get(), tout, h.y.get(), &t, task);
  h.t = t;
  h.end_call();
  Step s{sundials_handles::step_kind(flag), t, {}, {}};
  if (flag == ARK_ROOT_RETURN) {
    s.roots.resize(h.system->root_count());
    h.check(ERKStepGetRootInfo(h.memory.get(), s.roots.data()), "ERKStepGetRootInfo");
  } else if (flag < 0) {
    s.failure = flag_name(flag) + (h.last_message.empty() ? "" : ": " + h.last_message);
  }
  return s;
}

void ErkIntegrator::interpolate(double t, std::span<double> y) const {
  Handles& h = *handles_;
  h.check(ERKStepGetDky(h.memory.get(), t, 0, h.interpolant.get()), "ERKStepGetDky");
  const double* v = N_VGetArrayPointer(h.interpolant.get());
  std::copy(v, v + std::min<std::size_t>(y.size(), h.system->size()), y.begin());
}

std::span<const double> ErkIntegrator::state() const {
  return {N_VGetArrayPointer(handles_->y.get()),
          static_cast<std::size_t>(handles_->system->size())};
}

double ErkIntegrator::time() const { return handles_->t; }

IntegratorStats ErkIntegrator::stats() const {
  void* mem = handles_->memory.get();
  IntegratorStats s;
  ERKStepGetNumSteps(mem, &s.steps);
  ERKStepGetNumRhsEvals(mem, &s.rhs_evaluations);
  ERKStepGetNumErrTestFails(mem, &s.error_test_failures);
  if (handles_->system->root_count() > 0) ERKStepGetNumGEvals(mem, &s.root_evaluations);
  return s;
}

}  // namespace gaitlab
