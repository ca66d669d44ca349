// The options of the integrators and of the events, shared by `gaitlab
// simulate`, `gaitlab replay` and a study file's [study] section.
#pragma once

#include "integrators/ode_integrator.hpp"
#include "integrators/replay.hpp"
#include "integrators/walker_ode.hpp"
#include "options/option_values.hpp"

namespace gaitlab {

po::options_description integrator_options();
po::options_description event_options();
// A replay's torque input (input, fs, interp, points; with the defaults of
// `defaults`), then the integrator's and the events' options.
po::options_description replay_options(const ReplaySettings& defaults, const std::string& fs_help);

// Throw OptionError naming the option for a bad value.
IntegratorSettings integrator_settings_from(const po::variables_map& vm);
EventSettings event_settings_from(const po::variables_map& vm);
ReplaySettings replay_settings_from(const po::variables_map& vm);

}  // namespace gaitlab
