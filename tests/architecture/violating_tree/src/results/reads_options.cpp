// A source that breaks the rule twice: the checker must name both.
#include <boost/program_options.hpp>

#include "cli/command.hpp"
