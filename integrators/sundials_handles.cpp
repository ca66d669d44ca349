#include "integrators/sundials_handles.hpp"

#include <arkode/arkode_erkstep.h>
#include <cvodes/cvodes.h>
#include <sundials/sundials_config.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cstdlib>
#include <utility>

#include "integrators/serial_vector_ops.hpp"

static_assert(SUNDIALS_VERSION_MAJOR == 6, "integrators/ is written against the SUNDIALS 6 API");

namespace gaitlab::sundials_handles {

const Package kCvode{
    .return_flag_name = &CVodeGetReturnFlagName,
    .free = &CVodeFree,
    .normal = CV_NORMAL,
    .one_step = CV_ONE_STEP,
    .set_error_handler = {&CVodeSetErrHandlerFn, "CVodeSetErrHandlerFn"},
    .set_user_data = {&CVodeSetUserData, "CVodeSetUserData"},
    .scalar_tolerances = {&CVodeSStolerances, "CVodeSStolerances"},
    .weight_function = {&CVodeWFtolerances, "CVodeWFtolerances"},
    .set_max_num_steps = {&CVodeSetMaxNumSteps, "CVodeSetMaxNumSteps"},
    .set_max_step = {&CVodeSetMaxStep, "CVodeSetMaxStep"},
    .root_init = {&CVodeRootInit, "CVodeRootInit"},
    .set_root_direction = {&CVodeSetRootDirection, "CVodeSetRootDirection"},
    .set_stop_time = {&CVodeSetStopTime, "CVodeSetStopTime"},
    .evolve = {&CVode, "CVode"},
    .get_root_info = {&CVodeGetRootInfo, "CVodeGetRootInfo"},
    .get_dky = {&CVodeGetDky, "CVodeGetDky"},
};

const Package kErkStep{
    .return_flag_name = &ERKStepGetReturnFlagName,
    .free = &ERKStepFree,
    .normal = ARK_NORMAL,
    .one_step = ARK_ONE_STEP,
    .set_error_handler = {&ERKStepSetErrHandlerFn, "ERKStepSetErrHandlerFn"},
    .set_user_data = {&ERKStepSetUserData, "ERKStepSetUserData"},
    .scalar_tolerances = {&ERKStepSStolerances, "ERKStepSStolerances"},
    .weight_function = {&ERKStepWFtolerances, "ERKStepWFtolerances"},
    .set_max_num_steps = {&ERKStepSetMaxNumSteps, "ERKStepSetMaxNumSteps"},
    .set_max_step = {&ERKStepSetMaxStep, "ERKStepSetMaxStep"},
    .root_init = {&ERKStepRootInit, "ERKStepRootInit"},
    .set_root_direction = {&ERKStepSetRootDirection, "ERKStepSetRootDirection"},
    .set_stop_time = {&ERKStepSetStopTime, "ERKStepSetStopTime"},
    .evolve = {&ERKStepEvolve, "ERKStepEvolve"},
    .get_root_info = {&ERKStepGetRootInfo, "ERKStepGetRootInfo"},
    .get_dky = {&ERKStepGetDky, "ERKStepGetDky"},
};

std::string flag_name(const Package& package, int flag) {
  const std::unique_ptr<char, decltype(&std::free)> name(package.return_flag_name(flag),
                                                         &std::free);
  return name ? std::string(name.get()) : "flag " + std::to_string(flag);
}

void check(const Package& package, int flag, const char* call, const std::string& last_message) {
  if (flag < 0) {
    throw std::invalid_argument(std::string(call) + " failed: " + flag_name(package, flag) +
                                (last_message.empty() ? "" : " (" + last_message + ")"));
  }
}

Memory owned_memory(const Package& package, void* memory, const char* what) {
  if (!memory) throw std::runtime_error(std::string("SUNDIALS could not allocate ") + what);
  return Memory(memory, MemoryDeleter{&package});
}

VectorArray::VectorArray(int count, N_Vector like)
    : count_(count), vectors_(N_VCloneVectorArray(count, like)) {
  if (!vectors_) throw std::runtime_error("SUNDIALS could not allocate the sensitivity vectors");
}

VectorArray::~VectorArray() { N_VDestroyVectorArray(vectors_, count_); }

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

int CallbackState::jacobian(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector,
                            N_Vector, N_Vector) {
  return guarded(data, [&](CallbackState& s) {
    s.system->jacobian(t, N_VGetArrayPointer(y), SUNDenseMatrix_Data(J));  // column-major
    return 0;
  });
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
