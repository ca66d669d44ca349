#include "integrators/sundials_handles.hpp"

#include <algorithm>

namespace gaitlab::sundials_handles {

Vector serial_vector(sunindextype n, SUNContext context, const double* values) {
  Vector v = owned<VectorDeleter>(N_VNew_Serial(n, context), "a state vector");
  if (values) std::copy(values, values + n, N_VGetArrayPointer(v.get()));
  if (N_VEnableFusedOps_Serial(v.get(), SUNTRUE) != 0) {
    throw std::runtime_error("SUNDIALS refused fused vector operations");
  }
  return v;
}

}  // namespace gaitlab::sundials_handles
