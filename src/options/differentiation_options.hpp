// The options that choose and tune a differentiator, declared once for
// `gaitlab inverse` and a study file's inverse arms ([arm.NAME]).
#pragma once

#include <string>

#include <optional>

#include "options/option_values.hpp"
#include "signal/differentiation.hpp"

namespace gaitlab {

// "differentiate" (with `default_method` and the extra choice `none` when
// `allow_none`), then the methods' settings: cutoff, savgol-window,
// savgol-order, end-extension, end-fit, spline-order, spline-criterion,
// spline-lambda.
po::options_description differentiation_options(const std::string& default_method, bool allow_none);

struct DifferentiationChoice {
  std::optional<Differentiation> method;  // empty for "none"
  DifferentiationSettings settings;
};
// Throws OptionError naming the option for a bad value.
DifferentiationChoice differentiation_from(const po::variables_map& vm);

}  // namespace gaitlab
