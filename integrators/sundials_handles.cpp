#include "integrators/sundials_handles.hpp"

#include "integrators/serial_vector_ops.hpp"

#include <arkode/arkode.h>
#include <cvodes/cvodes.h>

#include <algorithm>
#include <utility>

namespace gaitlab::sundials_handles {

Vector serial_vector(sunindextype n, SUNContext context, const double* values) {
  Vector v = owned<VectorDeleter>(N_VNew_Serial(n, context), "a state vector");
  if (values) std::copy(values, values + n, N_VGetArrayPointer(v.get()));
  if (N_VEnableFusedOps_Serial(v.get(), SUNTRUE) != 0) {
    throw std::runtime_error("SUNDIALS refused fused vector operations");
  }
  use_compiled_serial_ops(v.get());
  return v;
}

int CallbackState::rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
  return guarded(data, [&](CallbackState& s) {
    return s.system->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) ? 0 : 1;
  });
}

int CallbackState::roots(sunrealtype t, N_Vector y, sunrealtype* g, void* data) {
  return guarded(data, [&](CallbackState& s) {
    s.system->roots(t, N_VGetArrayPointer(y), g);
    return 0;
  });
}

int CallbackState::error_weights(N_Vector y, N_Vector w, void* data) {
  return guarded(data, [&](CallbackState& s) {
    s.system->error_weights(N_VGetArrayPointer(y), s.rtol, s.atol, N_VGetArrayPointer(w));
    return 0;
  });
}

void CallbackState::error_text(int, const char*, const char* function, char* message, void* data) {
  static_cast<CallbackState*>(data)->last_message = std::string(function) + ": " + message;
}

static_assert(CV_SUCCESS == ARK_SUCCESS && CV_TSTOP_RETURN == ARK_TSTOP_RETURN &&
              CV_ROOT_RETURN == ARK_ROOT_RETURN);

OdeIntegrator::Step::Kind step_kind(int flag) {
  using Kind = OdeIntegrator::Step::Kind;
  return flag == CV_ROOT_RETURN ? Kind::root
         : flag < 0             ? Kind::failure
         : flag == CV_SUCCESS   ? Kind::stepped
                                : Kind::reached;
}

}  // namespace gaitlab::sundials_handles
