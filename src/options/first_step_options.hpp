// The options of the first-step problem and its solver, shared by `gaitlab
// optimize`, `gaitlab sweep` and `gaitlab reproduce`'s model, and their
// conversion to the library's settings. Bad values throw OptionError naming
// the option.
#pragma once

#include "optim/first_step_solution.hpp"
#include "options/option_values.hpp"

namespace gaitlab {

po::options_description first_step_problem_options();
po::options_description solver_options();

// A named preset (--problem), then every option given explicitly.
FirstStepDefinition first_step_definition_from(const po::variables_map& vm);
// The model's feet with --mu, --heel-length and --toe-length applied (both
// feet alike, so that the legs stay mirror images), validated.
FiveLinkModel with_foot_options(const po::variables_map& vm, const FiveLinkModel& model);
SolverOptions solver_options_from(const po::variables_map& vm);
MultiStartSettings multistart_settings_from(const po::variables_map& vm);

}  // namespace gaitlab
