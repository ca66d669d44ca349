// Fixed-size vector types of the five-link model and the index of each link's
// entry in them (spec: "Generalized coordinates").
#pragma once

#include <Eigen/Core>

namespace gaitlab {

// q, qd, qdd, Q and T all hold one entry per link in the spec's order
// (1, 2, 3, 4, 6), which is also the order of the CSV's torque columns
// (T1, T2, T3, T4, T6). Index them by name, never by bare number.
using Vector5 = Eigen::Matrix<double, 5, 1>;
using Matrix5 = Eigen::Matrix<double, 5, 5>;
using Vector2 = Eigen::Vector2d;

inline constexpr Eigen::Index kLink1 = 0;  // stance shank: th1, T1 (ankle)
inline constexpr Eigen::Index kLink2 = 1;  // stance thigh: th2, T2 (stance knee)
inline constexpr Eigen::Index kLink3 = 2;  // swing thigh:  th3, T3 (swing hip)
inline constexpr Eigen::Index kLink4 = 3;  // swing shank:  th4, T4 (swing knee)
inline constexpr Eigen::Index kLink6 = 4;  // HAT:          th6, T6 (stance hip)

// The paper's link number of each entry, for labels ("th6", "T6").
inline constexpr int kLinkNumber[5] = {1, 2, 3, 4, 6};

}  // namespace gaitlab
