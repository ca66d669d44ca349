// A planned motion as JSON, exactly: each coordinate's boundary states and
// Fourier coefficients and the duration, so that a replay evaluates the very
// trajectory the optimizer found (summary.json's "plan", with its "model").
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "io/json_file.hpp"
#include "model/parameters.hpp"
#include "trajectory/planned_motion.hpp"

namespace gaitlab {

Json plan_json(const PlannedMotion& plan);

struct PlanFile {
  std::filesystem::path file;  // the summary.json read
  ModelParameters model;
  PlannedMotion plan;
  // The steady step of a periodic continuation (summary.json's
  // "steady_plan"), in its own leg-swapped coordinates, when the plan has one.
  std::optional<PlannedMotion> continuation;
};

// Reads DIR/summary.json (or the file itself if `path` is a file) as written
// by `gaitlab optimize`. Throws std::runtime_error naming the file and the
// missing or malformed key.
PlanFile read_plan_file(const std::filesystem::path& path);

}  // namespace gaitlab
