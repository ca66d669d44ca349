#include "integrators/ode_integrator.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "integrators/cvode_integrator.hpp"
#include "integrators/erk_integrator.hpp"
#include "util/integrator_label.hpp"
#include "util/named_values.hpp"

namespace gaitlab {
namespace {

constexpr Named<OdeMethod> kMethods[] = {
    {OdeMethod::erk, "erk"}, {OdeMethod::adams, "adams"}, {OdeMethod::bdf, "bdf"}};
constexpr Named<ErkTable> kTables[] = {{ErkTable::fehlberg_13_7_8, "fehlberg78"},
                                       {ErkTable::dormand_prince_7_4_5, "dormand-prince45"},
                                       {ErkTable::verner_8_5_6, "verner65"}};
constexpr Named<NonlinearIteration> kIterations[] = {
    {NonlinearIteration::newton, "newton"}, {NonlinearIteration::fixed_point, "fixed-point"}};
constexpr Named<JacobianSource> kJacobians[] = {{JacobianSource::analytic, "analytic"},
                                                {JacobianSource::difference_quotient, "dq"}};

}  // namespace

OdeMethod parse_ode_method(const std::string& name) {
  return parse_named(kMethods, name, "method");
}
ErkTable parse_erk_table(const std::string& name) {
  return parse_named(kTables, name, "ERK table");
}
NonlinearIteration parse_nonlinear_iteration(const std::string& name) {
  return parse_named(kIterations, name, "iteration");
}
JacobianSource parse_jacobian_source(const std::string& name) {
  return parse_named(kJacobians, name, "jacobian");
}
std::string ode_method_name(OdeMethod m) { return name_of(kMethods, m); }
std::string erk_table_name(ErkTable t) { return name_of(kTables, t); }
std::string nonlinear_iteration_name(NonlinearIteration n) { return name_of(kIterations, n); }
std::string jacobian_source_name(JacobianSource j) { return name_of(kJacobians, j); }

std::string integrator_label(const IntegratorSettings& s) {
  return integrator_label(ode_method_name(s.method), erk_table_name(s.table),
                          nonlinear_iteration_name(s.iteration), jacobian_source_name(s.jacobian));
}

IntegratorSettings tightened(IntegratorSettings settings, double factor) {
  settings.rtol /= factor;
  settings.atol /= factor;
  return settings;
}

std::unique_ptr<OdeIntegrator> make_integrator(OdeSystem& system, double t0,
                                               std::span<const double> y0,
                                               const IntegratorSettings& settings) {
  for (double tolerance : {settings.rtol, settings.atol}) {
    if (!(tolerance > 0) || !std::isfinite(tolerance)) {
      throw std::invalid_argument("rtol and atol must be positive and finite");
    }
  }
  if (settings.method == OdeMethod::erk) {
    return std::make_unique<ErkIntegrator>(system, t0, y0, settings);
  }
  return std::make_unique<CvodeIntegrator>(system, t0, y0, settings);
}

}  // namespace gaitlab
