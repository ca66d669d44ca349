// The support exchange of walking: at touchdown the swing leg becomes the
// stance leg. With the new stance foot at the old swing ankle, the same
// physical posture reads (th1, th2, th3, th4) <- (th4, th3, th2, th1), th6
// unchanged (spec geometry: K1' = K2, H' = H, K2' = K1, A2' = A1). The map
// describes the same body only when the legs are alike, which
// leg_asymmetry() checks.
#pragma once

#include <string>

#include "model/parameters.hpp"
#include "model/types.hpp"

namespace gaitlab {

// Angles or rates after the legs swap roles; an involution.
Vector5 swap_legs(const Vector5& q);

// The index of the coordinate that coordinate j becomes under the swap
// (0 <-> 3, 1 <-> 2, 4 <-> 4).
constexpr Eigen::Index swapped_coordinate(Eigen::Index j) { return j == 4 ? 4 : 3 - j; }

// Empty when the stance and swing legs are mirror images (L1 = L4, L2 = L3,
// masses and inertias equal, D1 = L4 - D4, D2 = L3 - D3, L0 = L5, heel0 = heel5); otherwise
// the first mismatch, e.g. "model.M1 = 4.9 differs from model.M4 = 4.876".
std::string leg_asymmetry(const ModelParameters& p);

}  // namespace gaitlab
