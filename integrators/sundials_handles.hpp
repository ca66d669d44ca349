// What the SUNDIALS integrators share: RAII owners of their handles
// (vectors, matrices, solvers: a deleter per handle type and one checked
// constructor), the state their C callbacks reach through user_data, and
// the meaning of their return flags. Internal to integrators/.
#pragma once

#include <nvector/nvector_serial.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "integrators/ode_integrator.hpp"

namespace gaitlab::sundials_handles {

struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct NonlinearSolverDeleter {
  void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
};

using Vector = std::unique_ptr<_generic_N_Vector, VectorDeleter>;
using Matrix = std::unique_ptr<_generic_SUNMatrix, MatrixDeleter>;
using LinearSolver = std::unique_ptr<_generic_SUNLinearSolver, LinearSolverDeleter>;
using NonlinearSolver = std::unique_ptr<_generic_SUNNonlinearSolver, NonlinearSolverDeleter>;

// Takes ownership of `handle`; a null handle (SUNDIALS could not allocate)
// throws std::runtime_error naming `what`.
template <typename D, typename T>
std::unique_ptr<std::remove_pointer_t<T>, D> owned(T handle, const char* what) {
  if (!handle) throw std::runtime_error(std::string("SUNDIALS could not allocate ") + what);
  return std::unique_ptr<std::remove_pointer_t<T>, D>(handle);
}

// A serial vector of n entries, copied from `values` (n of them) when given,
// with fused kernels on and its arithmetic compiled with this project
// (integrators/serial_vector_ops.hpp: Debian's library is built without
// optimisation): for a 10-state system the integrators' per-step vector
// work, not the right-hand side, was most of the cost.
Vector serial_vector(sunindextype n, SUNContext context, const double* values = nullptr);

// What the callbacks reach through user_data (pass a CallbackState*): the
// system, an exception thrown inside a callback, kept until the integrator
// returns (it must not cross C code), and the integrator's last error text.
// The right-hand side, root and error-handler signatures are the same for
// CVODE and ARKODE (CVRhsFn / ARKRhsFn, CVRootFn / ARKRootFn,
// CVErrHandlerFn / ARKErrHandlerFn).
struct CallbackState {
  OdeSystem* system = nullptr;
  double rtol = 0, atol = 0;  // what error_weights passes on
  std::exception_ptr error;
  std::string last_message;

  // f() inside a try: an exception is kept and -1 (unrecoverable) returned.
  template <typename F>
  static int guarded(void* data, F&& f) {
    auto* state = static_cast<CallbackState*>(data);
    try {
      return f(*state);
    } catch (...) {
      state->error = std::current_exception();
      return -1;
    }
  }
  // A positive return is "recoverable": the integrator retries with a
  // smaller step (a non-finite right-hand side).
  static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data);
  static int roots(sunrealtype t, N_Vector y, sunrealtype* g, void* data);
  // CVEwtFn / ARKEwtFn: the system's error weights (has_error_weights()).
  static int error_weights(N_Vector y, N_Vector w, void* data);
  static void error_text(int, const char*, const char* function, char* message, void* data);

  // Before a call into the integrator: forget the last one's error text.
  void begin_call() { last_message.clear(); }
  // After it: rethrows what a callback threw.
  void end_call() {
    if (error) std::rethrow_exception(std::exchange(error, nullptr));
  }
};

// A step's kind from the flag CVode or ERKStepEvolve returned (their
// success, stop-time and root returns share the values 0, 1 and 2).
OdeIntegrator::Step::Kind step_kind(int flag);

}  // namespace gaitlab::sundials_handles
