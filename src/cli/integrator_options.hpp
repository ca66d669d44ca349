// Command-line options of the CVODE integrator and of the events, shared by
// `gaitlab simulate` and `gaitlab replay`.
#pragma once

#include "cli/command.hpp"
#include "integrators/ode_integrator.hpp"
#include "integrators/walker_ode.hpp"

namespace gaitlab::cli {

po::options_description integrator_options();
po::options_description event_options();

// Throw std::invalid_argument naming the option for a bad value.
IntegratorSettings integrator_settings_from(const po::variables_map& vm);
EventSettings event_settings_from(const po::variables_map& vm);

}  // namespace gaitlab::cli
