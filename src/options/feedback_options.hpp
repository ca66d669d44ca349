// The options of a tracking controller around the plan (docs/feedback.md),
// shared by `gaitlab replay`, `gaitlab simulate` and a study's arms.
#pragma once

#include "integrators/feedback.hpp"
#include "options/option_values.hpp"

namespace gaitlab {

po::options_description feedback_options();
// Throws OptionError naming the option for a bad value.
FeedbackSettings feedback_settings_from(const po::variables_map& vm);

}  // namespace gaitlab
