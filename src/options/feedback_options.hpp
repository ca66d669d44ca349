// The options of a tracking controller around the plan (docs/feedback.md),
// shared by `gaitlab replay`, `gaitlab simulate` and a study's arms.
#pragma once

#include "integrators/feedback.hpp"
#include "options/option_values.hpp"

namespace gaitlab {

// with_seed: a sensor-seed option (a study's arms draw theirs per trial).
po::options_description feedback_options(bool with_seed = true);
// Throws OptionError naming the option for a bad value.
FeedbackSettings feedback_settings_from(const po::variables_map& vm, bool with_seed = true);

}  // namespace gaitlab
