// Model parameter files: the [model] section of an INI file overrides any of
// the paper's values (spec: "every value is overridable from a parameter file").
#pragma once

#include <filesystem>

#include "model/parameters.hpp"

namespace gaitlab {

// Reads the [model] section of an INI file:
//   [model]
//   defaults = paper   # or none: then every parameter must be given
//   M6 = 60.0          # kg; any of L0..L5, D1..D6, M1..M6, I1..I6, g
// Keys not given keep the paper's value (defaults = paper). Other sections are
// ignored, so an experiment file can serve as a parameter file. The result is
// validated. Throws std::runtime_error "FILE: ..." naming the key for an
// unknown key, a value that is not a number, a missing key under
// defaults = none, or a value that validate() rejects.
ModelParameters read_parameter_file(const std::filesystem::path& path);

}  // namespace gaitlab
