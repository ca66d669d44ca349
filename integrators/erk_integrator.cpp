#include "integrators/erk_integrator.hpp"

#include <arkode/arkode_erkstep.h>

#include <memory>
#include <stdexcept>

namespace gaitlab {
namespace {

using namespace sundials_handles;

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

std::unique_ptr<Integration> erk_handles(OdeSystem& system, double t0, std::span<const double> y0,
                                         const IntegratorSettings& settings) {
  if (settings.method != OdeMethod::erk) {
    throw std::invalid_argument("ERKStep integrates erk, not " + ode_method_name(settings.method));
  }
  auto handles = std::make_unique<Integration>(kErkStep, system, t0, y0);
  Integration& h = *handles;
  h.memory = owned_memory(kErkStep, ERKStepCreate(&CallbackState::rhs, t0, h.y.get(), h.context),
                          "the ERKStep memory");
  void* mem = h.memory.get();
  h.attach();
  h.check(ERKStepSetTableNum(mem, table_id(settings.table)), "ERKStepSetTableNum");
  h.configure(settings);
  // Outputs and event times between steps come from this interpolant, so it
  // must not be the weak link: the highest degree ARKODE offers.
  h.check(ERKStepSetInterpolantDegree(mem, ARK_INTERP_MAX_DEGREE), "ERKStepSetInterpolantDegree");
  if (system.root_count() > 0) {
    h.check(ERKStepSetNoInactiveRootWarn(mem), "ERKStepSetNoInactiveRootWarn");
  }
  return handles;
}

}  // namespace

ErkIntegrator::ErkIntegrator(OdeSystem& system, double t0, std::span<const double> y0,
                             const IntegratorSettings& settings)
    : SundialsIntegrator(erk_handles(system, t0, y0, settings)) {}

IntegratorStats ErkIntegrator::stats() const {
  void* mem = integration().memory.get();
  IntegratorStats s;
  ERKStepGetNumSteps(mem, &s.steps);
  ERKStepGetNumRhsEvals(mem, &s.rhs_evaluations);
  ERKStepGetNumErrTestFails(mem, &s.error_test_failures);
  if (integration().system->root_count() > 0) ERKStepGetNumGEvals(mem, &s.root_evaluations);
  return s;
}

}  // namespace gaitlab
