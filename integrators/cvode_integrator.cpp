#include "integrators/cvode_integrator.hpp"

#include <cvodes/cvodes.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <memory>
#include <stdexcept>

namespace gaitlab {
namespace {

using namespace sundials_handles;

// CVODE's handles: the shared ones and its iteration's solvers.
struct CvodeHandles final : Integration {
  using Integration::Integration;
  // The CVODE memory goes before the solvers and the matrix it was given.
  ~CvodeHandles() override { memory.reset(); }

  Matrix matrix;
  LinearSolver linear_solver;  // with Newton
  NonlinearSolver nonlinear_solver;
};

std::unique_ptr<Integration> cvode_handles(OdeSystem& system, double t0, std::span<const double> y0,
                                           const IntegratorSettings& settings) {
  if (settings.method == OdeMethod::erk) {
    throw std::invalid_argument("CVODE integrates adams and bdf, not erk");
  }
  auto handles = std::make_unique<CvodeHandles>(kCvode, system, t0, y0);
  CvodeHandles& h = *handles;
  h.memory = owned_memory(
      kCvode, CVodeCreate(settings.method == OdeMethod::bdf ? CV_BDF : CV_ADAMS, h.context),
      "the CVODE memory");
  void* mem = h.memory.get();
  h.attach();
  h.check(CVodeInit(mem, &CallbackState::rhs, t0, h.y.get()), "CVodeInit");
  h.configure(settings);

  const sunindextype n = system.size();
  if (settings.iteration == NonlinearIteration::fixed_point) {
    h.nonlinear_solver = owned<NonlinearSolverDeleter>(
        SUNNonlinSol_FixedPoint(h.y.get(), 0, h.context), "a fixed-point solver");
    h.check(CVodeSetNonlinearSolver(mem, h.nonlinear_solver.get()), "CVodeSetNonlinearSolver");
  } else {
    h.matrix = owned<MatrixDeleter>(SUNDenseMatrix(n, n, h.context), "a dense matrix");
    h.linear_solver = owned<LinearSolverDeleter>(
        SUNLinSol_Dense(h.y.get(), h.matrix.get(), h.context), "a dense linear solver");
    h.check(CVodeSetLinearSolver(mem, h.linear_solver.get(), h.matrix.get()),
            "CVodeSetLinearSolver");
    if (settings.jacobian == JacobianSource::analytic) {
      if (!system.has_jacobian()) {
        throw std::invalid_argument("an analytic Jacobian was asked for, the system has none");
      }
      h.check(CVodeSetJacFn(mem, &CallbackState::jacobian), "CVodeSetJacFn");
    }
  }
  return handles;
}

}  // namespace

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, double t0, std::span<const double> y0,
                                 const IntegratorSettings& settings)
    : SundialsIntegrator(cvode_handles(system, t0, y0, settings)) {}

IntegratorStats CvodeIntegrator::stats() const {
  const auto& h = static_cast<const CvodeHandles&>(integration());
  void* mem = h.memory.get();
  IntegratorStats s;
  long v = 0;
  CVodeGetNumSteps(mem, &s.steps);
  CVodeGetNumRhsEvals(mem, &s.rhs_evaluations);
  CVodeGetNumErrTestFails(mem, &s.error_test_failures);
  CVodeGetNumNonlinSolvConvFails(mem, &s.nonlinear_failures);
  if (h.system->root_count() > 0) CVodeGetNumGEvals(mem, &s.root_evaluations);
  if (h.linear_solver) {
    CVodeGetNumJacEvals(mem, &s.jacobian_evaluations);
    CVodeGetNumLinRhsEvals(mem, &v);
    s.rhs_evaluations += v;
  }
  return s;
}

}  // namespace gaitlab
