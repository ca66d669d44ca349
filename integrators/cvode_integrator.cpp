#include "integrators/cvode_integrator.hpp"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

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

// CVodeGetReturnFlagName returns a malloc'ed string the caller must free.
std::string flag_name(int flag) {
  const std::unique_ptr<char, decltype(&std::free)> name(CVodeGetReturnFlagName(flag), &std::free);
  return name ? std::string(name.get()) : "flag " + std::to_string(flag);
}

struct CvodeMemoryDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

}  // namespace

struct CvodeIntegrator::Handles : sundials_handles::CallbackState {
  // Declaration order is destruction order reversed: the CVODE memory goes
  // first, the context last.
  sundials::Context context;
  sundials_handles::Vector y;
  sundials_handles::Vector interpolant;  // interpolate()'s output
  sundials_handles::Matrix matrix;
  sundials_handles::LinearSolver linear_solver;
  sundials_handles::NonlinearSolver nonlinear_solver;
  std::unique_ptr<void, CvodeMemoryDeleter> memory;

  double t = 0;
  bool linear = false;  // a linear solver is attached (Newton)

  void check(int flag, const char* call) const {
    if (flag < 0) {
      throw std::invalid_argument(std::string(call) + " failed: " + flag_name(flag) +
                                  (last_message.empty() ? "" : " (" + last_message + ")"));
    }
  }

  static int jacobian(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector,
                      N_Vector, N_Vector) {
    return guarded(data, [&](CallbackState& s) {
      s.system->jacobian(t, N_VGetArrayPointer(y), SUNDenseMatrix_Data(J));  // column-major
      return 0;
    });
  }
};

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, double t0, std::span<const double> y0,
                                 const IntegratorSettings& settings)
    : handles_(std::make_unique<Handles>()) {
  using namespace sundials_handles;
  if (settings.method == OdeMethod::erk) {
    throw std::invalid_argument("CVODE integrates adams and bdf, not erk");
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
  h.memory = owned<CvodeMemoryDeleter>(
      CVodeCreate(settings.method == OdeMethod::bdf ? CV_BDF : CV_ADAMS, h.context),
      "the CVODE memory");
  void* mem = h.memory.get();
  CallbackState* state = &h;  // what every callback's user_data points at
  h.check(CVodeSetErrHandlerFn(mem, &CallbackState::error_text, state), "CVodeSetErrHandlerFn");
  h.check(CVodeInit(mem, &CallbackState::rhs, t0, h.y.get()), "CVodeInit");
  h.check(CVodeSetUserData(mem, state), "CVodeSetUserData");
  if (system.has_error_weights()) {
    h.rtol = settings.rtol;
    h.atol = settings.atol;
    h.check(CVodeWFtolerances(mem, &CallbackState::error_weights), "CVodeWFtolerances");
  } else {
    h.check(CVodeSStolerances(mem, settings.rtol, settings.atol), "CVodeSStolerances");
  }
  h.check(CVodeSetMaxNumSteps(mem, settings.max_steps), "CVodeSetMaxNumSteps");
  if (settings.max_step > 0) h.check(CVodeSetMaxStep(mem, settings.max_step), "CVodeSetMaxStep");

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
    h.linear = true;
    if (settings.jacobian == JacobianSource::analytic) {
      if (!system.has_jacobian()) {
        throw std::invalid_argument("an analytic Jacobian was asked for, the system has none");
      }
      h.check(CVodeSetJacFn(mem, &Handles::jacobian), "CVodeSetJacFn");
    }
  }
  if (system.root_count() > 0) {
    h.check(CVodeRootInit(mem, system.root_count(), &CallbackState::roots), "CVodeRootInit");
    if (system.root_directions()) {
      std::vector<int> directions(system.root_directions(),
                                  system.root_directions() + system.root_count());
      h.check(CVodeSetRootDirection(mem, directions.data()), "CVodeSetRootDirection");
    }
  }
}

CvodeIntegrator::~CvodeIntegrator() = default;
CvodeIntegrator::CvodeIntegrator(CvodeIntegrator&&) noexcept = default;
CvodeIntegrator& CvodeIntegrator::operator=(CvodeIntegrator&&) noexcept = default;

void CvodeIntegrator::set_stop_time(double t_stop) {
  handles_->check(CVodeSetStopTime(handles_->memory.get(), t_stop), "CVodeSetStopTime");
}

CvodeIntegrator::Step CvodeIntegrator::advance(double tout) {
  Step s = step(tout, CV_NORMAL);
  if (s.kind == Step::Kind::stepped) s.kind = Step::Kind::reached;  // CV_SUCCESS: at tout
  return s;
}

CvodeIntegrator::Step CvodeIntegrator::step(double tout) { return step(tout, CV_ONE_STEP); }

CvodeIntegrator::Step CvodeIntegrator::step(double tout, int task) {
  Handles& h = *handles_;
  h.begin_call();
  sunrealtype t = h.t;
  const int flag = CVode(h.memory.get(), tout, h.y.get(), &t, task);
  h.t = t;
  h.end_call();
  Step step{sundials_handles::step_kind(flag), t, {}, {}};
  if (flag == CV_ROOT_RETURN) {
    step.roots.resize(h.system->root_count());
    h.check(CVodeGetRootInfo(h.memory.get(), step.roots.data()), "CVodeGetRootInfo");
  } else if (flag < 0) {
    step.failure = flag_name(flag) + (h.last_message.empty() ? "" : ": " + h.last_message);
  }
  return step;
}

void CvodeIntegrator::interpolate(double t, std::span<double> y) const {
  Handles& h = *handles_;
  h.check(CVodeGetDky(h.memory.get(), t, 0, h.interpolant.get()), "CVodeGetDky");
  const double* v = N_VGetArrayPointer(h.interpolant.get());
  std::copy(v, v + std::min<std::size_t>(y.size(), h.system->size()), y.begin());
}

std::span<const double> CvodeIntegrator::state() const {
  return {N_VGetArrayPointer(handles_->y.get()),
          static_cast<std::size_t>(handles_->system->size())};
}

double CvodeIntegrator::time() const { return handles_->t; }

IntegratorStats CvodeIntegrator::stats() const {
  void* mem = handles_->memory.get();
  IntegratorStats s;
  long v = 0;
  CVodeGetNumSteps(mem, &s.steps);
  CVodeGetNumRhsEvals(mem, &s.rhs_evaluations);
  CVodeGetNumErrTestFails(mem, &s.error_test_failures);
  CVodeGetNumNonlinSolvConvFails(mem, &s.nonlinear_failures);
  if (handles_->system->root_count() > 0) CVodeGetNumGEvals(mem, &s.root_evaluations);
  if (handles_->linear) {
    CVodeGetNumJacEvals(mem, &s.jacobian_evaluations);
    CVodeGetNumLinRhsEvals(mem, &v);
    s.rhs_evaluations += v;
  }
  return s;
}

}  // namespace gaitlab
