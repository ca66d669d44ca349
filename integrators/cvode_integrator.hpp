// The one owner of SUNDIALS CVODE objects in gaitlab: context, state vector,
// dense matrix, linear and nonlinear solvers and the CVODE memory, each freed
// by RAII. Move-only; one context per integrator, so integrators on
// different threads share nothing (toolchain notes: one SUNContext per
// thread). Every CVODE return flag is checked in one place.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "integrators/ode_system.hpp"

namespace gaitlab {

enum class OdeMethod { bdf, adams };
enum class NonlinearIteration { newton, fixed_point };
enum class JacobianSource { analytic, difference_quotient };

OdeMethod parse_ode_method(const std::string& name);                    // "bdf", "adams"
NonlinearIteration parse_nonlinear_iteration(const std::string& name);  // "newton", "fixed-point"
JacobianSource parse_jacobian_source(const std::string& name);          // "analytic", "dq"
std::string ode_method_name(OdeMethod m);
std::string nonlinear_iteration_name(NonlinearIteration n);
std::string jacobian_source_name(JacobianSource j);

// Defaults: Adams-Moulton with fixed-point iteration. The walker is unstable
// but not stiff (eigenvalues near +-20-30 1/s around upright), so accuracy,
// not stability, limits the step, and the least work per step wins: no
// Jacobian, no linear solves (docs/direct.md, "Integrator comparison").
struct CvodeSettings {
  OdeMethod method = OdeMethod::adams;
  NonlinearIteration iteration = NonlinearIteration::fixed_point;
  JacobianSource jacobian = JacobianSource::analytic;
  double rtol = 1e-8;
  double atol = 1e-10;      // rad and rad/s alike
  long max_steps = 100000;  // CVODE's mxstep: steps allowed between two outputs
  double max_step = 0;      // s; 0: no limit
};

// CVODE's counters after a run.
struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;  // by the method, plus those for difference-quotient Jacobians
  long jacobian_evaluations = 0;
  long error_test_failures = 0;
  long nonlinear_failures = 0;
  long root_evaluations = 0;
};

class CvodeIntegrator {
 public:
  // Throws std::invalid_argument for settings CVODE refuses (the flag's name
  // in the message), std::runtime_error if SUNDIALS cannot allocate.
  CvodeIntegrator(OdeSystem& system, double t0, std::span<const double> y0,
                  const CvodeSettings& settings);
  ~CvodeIntegrator();
  CvodeIntegrator(CvodeIntegrator&&) noexcept;
  CvodeIntegrator& operator=(CvodeIntegrator&&) noexcept;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Never integrate past t_stop (inputs are not defined beyond it).
  void set_stop_time(double t_stop);

  struct Step {
    enum class Kind { reached, stepped, root, failure } kind;
    double t;                // where the solution now is
    std::vector<int> roots;  // with kind == root: +-1 per root function that crossed
    std::string failure;     // with kind == failure: CVODE's flag name and what it means
  };
  // Integrates to tout (CV_NORMAL), stopping early at a root. A CVODE
  // failure is a result (kind failure), not an exception.
  Step advance(double tout);
  // One internal step towards tout (CV_ONE_STEP): kind stepped, root, failure,
  // or reached at the stop time. Outputs inside the step come from
  // interpolate(), which is far cheaper than one CVode return per output.
  Step step(double tout);
  // CVODE's interpolant at t within the last step: the state there.
  void interpolate(double t, std::span<double> y) const;

  std::span<const double> state() const;  // at time()
  double time() const;
  IntegratorStats stats() const;

 private:
  Step step(double tout, int task);

  struct Handles;
  std::unique_ptr<Handles> handles_;
};

}  // namespace gaitlab
