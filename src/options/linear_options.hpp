// The options of the linear theory (docs/sensitivity.md): CVODES' method and
// tolerances for the variational equations, the fine grid of the noise and
// the draws of the predicted Gaussian; shared by `gaitlab sensitivity` and a
// study file's [study] section (with `linear = on`).
#pragma once

#include "integrators/sensitivity.hpp"
#include "options/option_values.hpp"

namespace gaitlab {

po::options_description linear_options();
// Throws OptionError naming the option for a bad value.
LinearSettings linear_settings_from(const po::variables_map& vm);

}  // namespace gaitlab
