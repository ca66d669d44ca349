// What the SUNDIALS integrators share: RAII owners of their handles
// (vectors, matrices, solvers, the integrator memory: a deleter per handle
// type and one checked constructor), the state their C callbacks reach
// through user_data, and the meaning of their return flags (one check, one
// flag name). Internal to integrators/.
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

// The C signatures CVODE's and ARKODE's callbacks share (CVErrHandlerFn and
// ARKErrHandlerFn, CVEwtFn and ARKEwtFn, CVRootFn and ARKRootFn).
using ErrorHandlerFn = void (*)(int, const char*, const char*, char*, void*);
using ErrorWeightsFn = int (*)(N_Vector, N_Vector, void*);
using RootFn = int (*)(sunrealtype, N_Vector, sunrealtype*, void*);

// A call `int f(void* memory, Args...)` of an integrator package, with the
// name its errors give.
template <typename... Args>
struct Call {
  int (*function)(void*, Args...);
  const char* name;
};

// What differs between CVODE(S) and ARKODE's ERKStep where their calls have
// the same signature: the shared stepping (integrators/sundials_integrator.hpp)
// and the memory's owner go through one of these.
struct Package {
  char* (*return_flag_name)(long int);  // a malloc'ed string
  void (*free)(void**);                 // CVodeFree, ERKStepFree
  int normal, one_step;                 // the tasks of evolve
  Call<ErrorHandlerFn, void*> set_error_handler;
  Call<void*> set_user_data;
  Call<sunrealtype, sunrealtype> scalar_tolerances;
  Call<ErrorWeightsFn> weight_function;
  Call<long int> set_max_num_steps;
  Call<sunrealtype> set_max_step;
  Call<int, RootFn> root_init;
  Call<int*> set_root_direction;
  Call<sunrealtype> set_stop_time;
  Call<sunrealtype, N_Vector, sunrealtype*, int> evolve;  // CVode, ERKStepEvolve
  Call<int*> get_root_info;
  Call<sunrealtype, int, N_Vector> get_dky;
};
extern const Package kCvode;    // CVODES, for CVODE's methods and the sensitivities
extern const Package kErkStep;  // ARKODE's ERKStep

// The flag's name from the package's GetReturnFlagName, or "flag N".
std::string flag_name(const Package& package, int flag);

// A negative flag throws std::invalid_argument: "CALL failed: FLAG_NAME",
// with the integrator's last error text in brackets when it gave one.
void check(const Package& package, int flag, const char* call, const std::string& last_message);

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
// The integrator memory (void*), freed by its package: SUNDIALS's own C++
// layer owns none.
struct MemoryDeleter {
  const Package* package = nullptr;
  void operator()(void* memory) const { package->free(&memory); }
};

using Vector = std::unique_ptr<_generic_N_Vector, VectorDeleter>;
using Matrix = std::unique_ptr<_generic_SUNMatrix, MatrixDeleter>;
using LinearSolver = std::unique_ptr<_generic_SUNLinearSolver, LinearSolverDeleter>;
using NonlinearSolver = std::unique_ptr<_generic_SUNNonlinearSolver, NonlinearSolverDeleter>;
using Memory = std::unique_ptr<void, MemoryDeleter>;

// Takes ownership of `handle`; a null handle (SUNDIALS could not allocate)
// throws std::runtime_error naming `what`.
template <typename D, typename T>
std::unique_ptr<std::remove_pointer_t<T>, D> owned(T handle, const char* what) {
  if (!handle) throw std::runtime_error(std::string("SUNDIALS could not allocate ") + what);
  return std::unique_ptr<std::remove_pointer_t<T>, D>(handle);
}
// The same for the memory `package` created.
Memory owned_memory(const Package& package, void* memory, const char* what);

// N_VCloneVectorArray's array of `count` vectors like `like`, freed with its
// count (N_VDestroyVectorArray).
class VectorArray {
 public:
  VectorArray(int count, N_Vector like);
  ~VectorArray();
  VectorArray(const VectorArray&) = delete;
  VectorArray& operator=(const VectorArray&) = delete;
  N_Vector* get() const { return vectors_; }
  double* data(int i) const { return N_VGetArrayPointer(vectors_[i]); }

 private:
  int count_;
  N_Vector* vectors_;
};

// A serial vector of n entries, copied from `values` (n of them) when given,
// with fused kernels on and its arithmetic compiled with this project
// (integrators/serial_vector_ops.hpp: Debian's library is built without
// optimisation, and for the walker's 10 states the integrators' vector work
// is a large part of a step; docs/performance.md).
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
  // CVLsJacFn: the system's Jacobian, column-major into the dense J.
  static int jacobian(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector,
                      N_Vector, N_Vector);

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
