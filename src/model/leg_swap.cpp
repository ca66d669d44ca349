#include "model/leg_swap.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gaitlab {

Vector5 swap_legs(const Vector5& q) {
  Vector5 s;
  for (Eigen::Index j = 0; j < 5; ++j) s(swapped_coordinate(j)) = q(j);
  return s;
}

std::string leg_asymmetry(const ModelParameters& p) {
  struct Pair {
    const char* a;
    double va;
    const char* b;
    double vb;
  };
  // COM distances are measured from the proximal joint of the stance chain
  // (ankle, knee) but from the hip side on the swing leg: mirror them.
  const Pair pairs[] = {{"model.L1", p.L1, "model.L4", p.L4},
                        {"model.L2", p.L2, "model.L3", p.L3},
                        {"model.L0", p.L0, "model.L5", p.L5},
                        {"model.heel0", p.heel0, "model.heel5", p.heel5},
                        {"model.M1", p.M1, "model.M4", p.M4},
                        {"model.M2", p.M2, "model.M3", p.M3},
                        {"model.I1", p.I1, "model.I4", p.I4},
                        {"model.I2", p.I2, "model.I3", p.I3},
                        {"model.D1", p.D1, "model.L4 - model.D4", p.L4 - p.D4},
                        {"model.D2", p.D2, "model.L3 - model.D3", p.L3 - p.D3}};
  for (const Pair& x : pairs) {
    // Relative roundoff of a difference of parameter-file values.
    if (std::abs(x.va - x.vb) > 1e-12 * std::max(std::abs(x.va), std::abs(x.vb))) {
      char m[160];
      std::snprintf(m, sizeof m, "%s = %.17g differs from %s = %.17g", x.a, x.va, x.b, x.vb);
      return m;
    }
  }
  return {};
}

}  // namespace gaitlab
