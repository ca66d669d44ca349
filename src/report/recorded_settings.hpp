// Settings as result records hold them (results/simulation_files.hpp's
// integrator_settings_json), read back in one place for tables and figures.
#pragma once

#include <string>

#include "io/json_file.hpp"

namespace gaitlab {

// util/integrator_label.hpp's label of a recorded integrator
// ({"method", "table"} or {"method", "iteration", "jacobian"}).
std::string recorded_integrator_label(const Json& integrator);

}  // namespace gaitlab
