// The reproduction study's settings as options ([reproduce] in
// experiments/reproduction.ini, or the command line), declared once.
#pragma once

#include "experiments/reproduction.hpp"
#include "options/option_values.hpp"

namespace gaitlab {

po::options_description reproduction_options();
// Validated (validate(ReproductionSettings)); a bad value throws OptionError
// naming the option.
ReproductionSettings reproduction_settings_from(const po::variables_map& vm);

}  // namespace gaitlab
