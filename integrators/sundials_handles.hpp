// RAII owners of the SUNDIALS handles the integrators share (vectors,
// matrices, solvers): a deleter per handle type and one checked constructor.
// Internal to integrators/.
#pragma once

#include <nvector/nvector_serial.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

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
// with fused kernels on: for a 10-state system the integrators' per-step
// vector work, not the right-hand side, is most of the cost.
Vector serial_vector(sunindextype n, SUNContext context, const double* values = nullptr);

}  // namespace gaitlab::sundials_handles
