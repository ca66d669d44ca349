// Experiments may not know the command line.
#pragma once
#include "options/option_values.hpp"
namespace po = boost::program_options;
