// Angle units: radians inside the code, degrees at the user interface, in
// files meant for reading and in plots (spec, "Frame and units"). The one
// place the conversion is written.
#pragma once

#include <numbers>

namespace gaitlab {

inline constexpr double kDegPerRad = 180 / std::numbers::pi;
inline constexpr double kRadPerDeg = std::numbers::pi / 180;

// deg * pi / 180, in that order (the rounding every earlier result used).
constexpr double radians(double deg) { return deg * std::numbers::pi / 180; }

}  // namespace gaitlab
