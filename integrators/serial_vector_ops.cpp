#include "integrators/serial_vector_ops.hpp"

#include <nvector/nvector_serial.h>

#include <cmath>
#include <stdexcept>

namespace gaitlab::sundials_handles {
namespace {

// The kernels follow nvector_serial.c of SUNDIALS 6.4.1: the same case
// analysis (a == 1, b == -1, a == b, ...), the same expressions and the
// same loop order, so not one bit of a result differs from the library's.
// Where the library's special cases give the same value as its general
// expression (1 * x == x, y += a x against a x + y), one loop serves.

sunindextype length(N_Vector v) { return NV_LENGTH_S(v); }
double* data(N_Vector v) { return NV_DATA_S(v); }

// z = a x + b y on arrays of n, by N_VLinearSum_Serial's cases. Only
// c (x + y) and c (x - y) differ in value from (a x) + (b y); the axpy
// cases (z aliasing y or x) give the values of the others.
void linear_sum(double a, const double* x, double b, const double* y, double* z, sunindextype n) {
  if (a == 1.0 && b == 1.0) {
    for (sunindextype i = 0; i < n; ++i) z[i] = x[i] + y[i];
  } else if ((a == 1.0 && b == -1.0) || (a == -1.0 && b == 1.0)) {
    const double* plus = a == 1.0 ? x : y;
    const double* minus = a == 1.0 ? y : x;
    for (sunindextype i = 0; i < n; ++i) z[i] = plus[i] - minus[i];
  } else if (a == 1.0 || b == 1.0) {
    const double c = a == 1.0 ? b : a;
    const double* scaled = a == 1.0 ? y : x;
    const double* other = a == 1.0 ? x : y;
    for (sunindextype i = 0; i < n; ++i) z[i] = (c * scaled[i]) + other[i];
  } else if (a == -1.0 || b == -1.0) {
    const double c = a == -1.0 ? b : a;
    const double* scaled = a == -1.0 ? y : x;
    const double* other = a == -1.0 ? x : y;
    for (sunindextype i = 0; i < n; ++i) z[i] = (c * scaled[i]) - other[i];
  } else if (a == b) {
    for (sunindextype i = 0; i < n; ++i) z[i] = a * (x[i] + y[i]);
  } else if (a == -b) {
    for (sunindextype i = 0; i < n; ++i) z[i] = a * (x[i] - y[i]);
  } else {
    for (sunindextype i = 0; i < n; ++i) z[i] = (a * x[i]) + (b * y[i]);
  }
}

// z = c x (the library's copy, negation and in-place cases have its value).
void scale(double c, const double* x, double* z, sunindextype n) {
  for (sunindextype i = 0; i < n; ++i) z[i] = c * x[i];
}

// z = sum c_i x_i, accumulated in i (N_VLinearCombination_Serial, nvec >= 3;
// its in-place cases accumulate the same terms in the same order); term(i)
// is x_i's data.
template <typename Term>
void combination(int count, const double* c, Term term, double* z, sunindextype n) {
  if (term(0) != z || c[0] != 1.0) {
    const double* x0 = term(0);
    for (sunindextype j = 0; j < n; ++j) z[j] = c[0] * x0[j];
  }
  for (int i = 1; i < count; ++i) {
    const double* xi = term(i);
    for (sunindextype j = 0; j < n; ++j) z[j] += c[i] * xi[j];
  }
}

double weighted_squares(const double* x, const double* w, sunindextype n) {
  double sum = 0;
  for (sunindextype i = 0; i < n; ++i) {
    const double p = x[i] * w[i];
    sum += p * p;
  }
  return sum;
}

double masked_weighted_squares(const double* x, const double* w, const double* id, sunindextype n) {
  double sum = 0;
  for (sunindextype i = 0; i < n; ++i) {
    if (id[i] > 0) {
      const double p = x[i] * w[i];
      sum += p * p;
    }
  }
  return sum;
}

// --- the operations table's entries ---

void linear_sum_op(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  linear_sum(a, data(x), b, data(y), data(z), length(x));
}

void const_op(double c, N_Vector z) {
  double* zd = data(z);
  for (sunindextype i = 0, n = length(z); i < n; ++i) zd[i] = c;
}

void prod_op(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] * yd[i];
}

void div_op(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] / yd[i];
}

void scale_op(double c, N_Vector x, N_Vector z) { scale(c, data(x), data(z), length(x)); }

void abs_op(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = std::fabs(xd[i]);
}

void inv_op(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = 1.0 / xd[i];
}

void add_const_op(N_Vector x, double b, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] + b;
}

double dot_op(N_Vector x, N_Vector y) {
  const double *xd = data(x), *yd = data(y);
  double sum = 0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) sum += xd[i] * yd[i];
  return sum;
}

double max_norm_op(N_Vector x) {
  const double* xd = data(x);
  double max = 0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) {
    if (std::fabs(xd[i]) > max) max = std::fabs(xd[i]);
  }
  return max;
}

double wsqrsum_op(N_Vector x, N_Vector w) { return weighted_squares(data(x), data(w), length(x)); }

double wrms_op(N_Vector x, N_Vector w) {
  return std::sqrt(wsqrsum_op(x, w) / static_cast<double>(length(x)));
}

double wsqrsum_mask_op(N_Vector x, N_Vector w, N_Vector id) {
  return masked_weighted_squares(data(x), data(w), data(id), length(x));
}

double wrms_mask_op(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(wsqrsum_mask_op(x, w, id) / static_cast<double>(length(x)));
}

double min_op(N_Vector x) {
  const double* xd = data(x);
  double min = xd[0];
  for (sunindextype i = 1, n = length(x); i < n; ++i) {
    if (xd[i] < min) min = xd[i];
  }
  return min;
}

int linear_combination_op(int count, double* c, N_Vector* x, N_Vector z) {
  if (count < 1) return -1;
  if (count == 1) {
    scale_op(c[0], x[0], z);
    return 0;
  }
  if (count == 2) {
    linear_sum_op(c[0], x[0], c[1], x[1], z);
    return 0;
  }
  combination(
      count, c, [x](int i) { return data(x[i]); }, data(z), length(z));
  return 0;
}

// Z_i = a_i x + Y_i (every case of N_VScaleAddMulti_Serial has this value).
int scale_add_multi_op(int count, double* a, N_Vector x, N_Vector* y, N_Vector* z) {
  if (count < 1) return -1;
  if (count == 1) {
    linear_sum_op(a[0], x, 1.0, y[0], z[0]);
    return 0;
  }
  const double* xd = data(x);
  const sunindextype n = length(x);
  for (int i = 0; i < count; ++i) {
    const double* yd = data(y[i]);
    double* zd = data(z[i]);
    for (sunindextype j = 0; j < n; ++j) zd[j] = a[i] * xd[j] + yd[j];
  }
  return 0;
}

int dot_multi_op(int count, N_Vector x, N_Vector* y, double* dots) {
  if (count < 1) return -1;
  for (int i = 0; i < count; ++i) dots[i] = dot_op(x, y[i]);
  return 0;
}

// The array form has the single form's cases, decided once for all pairs.
int linear_sum_array_op(int count, double a, N_Vector* x, double b, N_Vector* y, N_Vector* z) {
  if (count < 1) return -1;
  const sunindextype n = length(z[0]);
  for (int i = 0; i < count; ++i) linear_sum(a, data(x[i]), b, data(y[i]), data(z[i]), n);
  return 0;
}

int scale_array_op(int count, double* c, N_Vector* x, N_Vector* z) {
  if (count < 1) return -1;
  const sunindextype n = length(z[0]);
  for (int i = 0; i < count; ++i) scale(c[i], data(x[i]), data(z[i]), n);
  return 0;
}

int const_array_op(int count, double c, N_Vector* z) {
  if (count < 1) return -1;
  for (int i = 0; i < count; ++i) const_op(c, z[i]);
  return 0;
}

int wrms_array_op(int count, N_Vector* x, N_Vector* w, double* norms) {
  if (count < 1) return -1;
  for (int i = 0; i < count; ++i) norms[i] = wrms_op(x[i], w[i]);
  return 0;
}

int wrms_mask_array_op(int count, N_Vector* x, N_Vector* w, N_Vector id, double* norms) {
  if (count < 1) return -1;
  for (int i = 0; i < count; ++i) norms[i] = wrms_mask_op(x[i], w[i], id);
  return 0;
}

// Z[j][i] = a_j X[i] + Y[j][i].
int scale_add_multi_array_op(int count, int sums, double* a, N_Vector* x, N_Vector** y,
                             N_Vector** z) {
  if (count < 1 || sums < 1) return -1;
  const sunindextype n = length(x[0]);
  for (int i = 0; i < count; ++i) {
    const double* xd = data(x[i]);
    for (int j = 0; j < sums; ++j) {
      const double* yd = data(y[j][i]);
      double* zd = data(z[j][i]);
      for (sunindextype k = 0; k < n; ++k) zd[k] = a[j] * xd[k] + yd[k];
    }
  }
  return 0;
}

// Z[j] = sum_i c_i X[i][j], with the library's reductions to fewer terms.
int linear_combination_array_op(int count, int sums, double* c, N_Vector** x, N_Vector* z) {
  if (count < 1 || sums < 1) return -1;
  const sunindextype n = length(z[0]);
  for (int j = 0; j < count; ++j) {
    if (sums == 1) {
      scale(c[0], data(x[0][j]), data(z[j]), n);
    } else if (sums == 2) {
      linear_sum(c[0], data(x[0][j]), c[1], data(x[1][j]), data(z[j]), n);
    } else {
      combination(
          sums, c, [x, j](int i) { return data(x[i][j]); }, data(z[j]), n);
    }
  }
  return 0;
}

}  // namespace

void use_compiled_serial_ops(N_Vector v) {
  if (N_VGetVectorID(v) != SUNDIALS_NVEC_SERIAL) {
    throw std::logic_error("use_compiled_serial_ops: not a serial vector");
  }
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum_op;
  ops->nvconst = const_op;
  ops->nvprod = prod_op;
  ops->nvdiv = div_op;
  ops->nvscale = scale_op;
  ops->nvabs = abs_op;
  ops->nvinv = inv_op;
  ops->nvaddconst = add_const_op;
  ops->nvdotprod = dot_op;
  ops->nvmaxnorm = max_norm_op;
  ops->nvwrmsnorm = wrms_op;
  ops->nvwrmsnormmask = wrms_mask_op;
  ops->nvmin = min_op;
  ops->nvwsqrsumlocal = wsqrsum_op;
  ops->nvwsqrsummasklocal = wsqrsum_mask_op;
  ops->nvlinearcombination = linear_combination_op;
  ops->nvscaleaddmulti = scale_add_multi_op;
  ops->nvdotprodmulti = dot_multi_op;
  ops->nvlinearsumvectorarray = linear_sum_array_op;
  ops->nvscalevectorarray = scale_array_op;
  ops->nvconstvectorarray = const_array_op;
  ops->nvwrmsnormvectorarray = wrms_array_op;
  ops->nvwrmsnormmaskvectorarray = wrms_mask_array_op;
  ops->nvscaleaddmultivectorarray = scale_add_multi_array_op;
  ops->nvlinearcombinationvectorarray = linear_combination_array_op;
}

}  // namespace gaitlab::sundials_handles
