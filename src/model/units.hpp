// Angle units: radians inside the code, degrees at the user interface, in
// files meant for reading and in plots (spec, "Frame and units"). The one
// place the conversion is written.
#pragma once

#include <numbers>

namespace gaitlab {

inline constexpr double kDegPerRad = 180 / std::numbers::pi;
inline constexpr double kRadPerDeg = std::numbers::pi / 180;

// deg * pi / 180 and rad * 180 / pi, in that order: the rounding the lab's
// results were made with where a value is converted once (a threshold, a
// reported number); kRadPerDeg and kDegPerRad scale whole tables.
constexpr double radians(double deg) { return deg * std::numbers::pi / 180; }
constexpr double degrees(double rad) { return rad * 180 / std::numbers::pi; }

}  // namespace gaitlab
