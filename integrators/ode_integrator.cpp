#include "integrators/ode_integrator.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "integrators/cvode_integrator.hpp"
#include "integrators/erk_integrator.hpp"

namespace gaitlab {
namespace {

template <typename E>
using NameTable = std::initializer_list<std::pair<E, const char*>>;

constexpr NameTable<OdeMethod> kMethods = {
    {OdeMethod::erk, "erk"}, {OdeMethod::adams, "adams"}, {OdeMethod::bdf, "bdf"}};
constexpr NameTable<ErkTable> kTables = {{ErkTable::fehlberg_13_7_8, "fehlberg78"},
                                         {ErkTable::dormand_prince_7_4_5, "dormand-prince45"},
                                         {ErkTable::verner_8_5_6, "verner65"}};
constexpr NameTable<NonlinearIteration> kIterations = {
    {NonlinearIteration::newton, "newton"}, {NonlinearIteration::fixed_point, "fixed-point"}};
constexpr NameTable<JacobianSource> kJacobians = {{JacobianSource::analytic, "analytic"},
                                                  {JacobianSource::difference_quotient, "dq"}};

template <typename E>
E parse(NameTable<E> table, const std::string& name, const char* what) {
  std::string choices;
  for (const auto& [value, text] : table) {
    if (name == text) return value;
    choices += (choices.empty() ? "" : ", ") + std::string(text);
  }
  throw std::invalid_argument("unknown " + std::string(what) + " '" + name +
                              "' (choices: " + choices + ")");
}

template <typename E>
std::string name_of(NameTable<E> table, E value) {
  for (const auto& [v, text] : table) {
    if (v == value) return text;
  }
  return "?";
}

}  // namespace

OdeMethod parse_ode_method(const std::string& name) { return parse(kMethods, name, "method"); }
ErkTable parse_erk_table(const std::string& name) { return parse(kTables, name, "ERK table"); }
NonlinearIteration parse_nonlinear_iteration(const std::string& name) {
  return parse(kIterations, name, "iteration");
}
JacobianSource parse_jacobian_source(const std::string& name) {
  return parse(kJacobians, name, "jacobian");
}
std::string ode_method_name(OdeMethod m) { return name_of(kMethods, m); }
std::string erk_table_name(ErkTable t) { return name_of(kTables, t); }
std::string nonlinear_iteration_name(NonlinearIteration n) { return name_of(kIterations, n); }
std::string jacobian_source_name(JacobianSource j) { return name_of(kJacobians, j); }

std::string integrator_label(const IntegratorSettings& s) {
  if (s.method == OdeMethod::erk) return "erk/" + erk_table_name(s.table);
  std::string label = ode_method_name(s.method) + "/" + nonlinear_iteration_name(s.iteration);
  if (s.iteration == NonlinearIteration::newton)
    label += " (" + jacobian_source_name(s.jacobian) + ")";
  return label;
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
