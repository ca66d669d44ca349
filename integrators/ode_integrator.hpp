// The integrators of direct dynamics behind one interface: ARKODE's explicit
// Runge-Kutta (erk_integrator) and CVODE's Adams and BDF (cvode_integrator),
// with the settings that choose one and its tolerances. The walker started
// from rest amplifies an error made early in the step some 1e7 times by
// touchdown (docs/direct.md, "The numerical floor of a result"), so the method's global
// error, not its cost per step, decides what a replay measures.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "integrators/ode_system.hpp"

namespace gaitlab {

enum class OdeMethod {
  erk,    // ARKODE ERKStep: explicit Runge-Kutta with an embedded error estimate
  adams,  // CVODE: variable-order Adams-Moulton (orders 1-12)
  bdf,    // CVODE: variable-order BDF (orders 1-5), for stiff systems
};
// ARKODE's explicit tables (SUNDIALS 6.4's names, stages_embedding_order).
enum class ErkTable {
  fehlberg_13_7_8,       // order 8, 13 stages
  dormand_prince_7_4_5,  // order 5, 7 stages (FSAL)
  verner_8_5_6,          // order 6, 8 stages
};
enum class NonlinearIteration { newton, fixed_point };
enum class JacobianSource { analytic, difference_quotient };

OdeMethod parse_ode_method(const std::string& name);                    // "erk", "adams", "bdf"
ErkTable parse_erk_table(const std::string& name);                      // "fehlberg78", ...
NonlinearIteration parse_nonlinear_iteration(const std::string& name);  // "newton", "fixed-point"
JacobianSource parse_jacobian_source(const std::string& name);          // "analytic", "dq"
std::string ode_method_name(OdeMethod m);
std::string erk_table_name(ErkTable t);
std::string nonlinear_iteration_name(NonlinearIteration n);
std::string jacobian_source_name(JacobianSource j);

// Defaults: Fehlberg's 7(8) pair at rtol 1e-9, atol 1e-11. The walker is
// unstable but not stiff (eigenvalues near +-20-30 1/s), so accuracy, not
// stability, limits the step; an eighth-order method reaches the accuracy
// the instability demands in the fewest right-hand sides, and its error
// falls with the tolerance (docs/direct.md, "Integrator comparison").
struct IntegratorSettings {
  OdeMethod method = OdeMethod::erk;
  ErkTable table = ErkTable::fehlberg_13_7_8;                      // erk only
  NonlinearIteration iteration = NonlinearIteration::fixed_point;  // adams and bdf only
  JacobianSource jacobian = JacobianSource::analytic;              // with newton only
  double rtol = 1e-9;
  // rad and rad/s alike. It must shrink with rtol: at rest the rates are 0
  // and the angles ~1.6 rad, so an atol held fixed while rtol tightens ends
  // up deciding the error alone (what held Adams at 5e-4 deg before).
  double atol = 1e-11;
  long max_steps = 100000;  // steps allowed between two outputs
  double max_step = 0;      // s; 0: no limit
};

// "erk/fehlberg78", "adams/fixed-point", "bdf/newton (analytic)": what a
// report calls the method.
std::string integrator_label(const IntegratorSettings& settings);

// The same settings with rtol and atol divided by `factor`: the run that
// measures a result's numerical floor.
IntegratorSettings tightened(IntegratorSettings settings, double factor);

// The integrator's counters after a run.
struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;  // by the method, plus those for difference-quotient Jacobians
  long jacobian_evaluations = 0;
  long error_test_failures = 0;
  long nonlinear_failures = 0;
  long root_evaluations = 0;
};

class OdeIntegrator {
 public:
  virtual ~OdeIntegrator() = default;

  // Never integrate past t_stop (inputs are not defined beyond it).
  virtual void set_stop_time(double t_stop) = 0;

  struct Step {
    enum class Kind { reached, stepped, root, failure } kind;
    double t;                // where the solution now is
    std::vector<int> roots;  // with kind == root: +-1 per root function that crossed
    std::string failure;     // with kind == failure: the flag's name and what it means
  };
  // Integrates to tout, stopping early at a root. A failure of the method is
  // a result (kind failure), not an exception.
  virtual Step advance(double tout) = 0;
  // One internal step towards tout: kind stepped, root, failure, or reached
  // at the stop time. Outputs inside the step come from interpolate(), far
  // cheaper than one return per output.
  virtual Step step(double tout) = 0;
  // The method's dense output at t within the last step: the state there.
  virtual void interpolate(double t, std::span<double> y) const = 0;

  virtual std::span<const double> state() const = 0;  // at time()
  virtual double time() const = 0;
  virtual IntegratorStats stats() const = 0;
};

// The integrator `settings.method` names, on `system` from (t0, y0). Throws
// std::invalid_argument for settings the method refuses (naming the flag).
std::unique_ptr<OdeIntegrator> make_integrator(OdeSystem& system, double t0,
                                               std::span<const double> y0,
                                               const IntegratorSettings& settings);

}  // namespace gaitlab
