// Python keyword arguments as the command line's options: `starts=2` is
// `--starts=2`, parsed by the very options_description the CLI command uses,
// so names, defaults and checks cannot drift from the CLI's. Underscores in a
// keyword stand for dashes (max_evals: --max-evals).
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "options/option_values.hpp"

namespace gaitlab::python {

namespace py = pybind11;

// Each keyword as a command-line token ("--max-evals=5000"): numbers in
// their shortest round-trip text (Python's repr), True/False as "true" and
// "false" (a switch, such as --toe, as itself or nothing), lists and tuples
// joined by commas; None leaves the option out.
std::vector<std::string> keyword_tokens(const po::options_description& options,
                                        const py::dict& keywords);

// The tokens parsed and checked as the CLI parses them. Throws
// po::error for an unknown option or a malformed value.
po::variables_map parse_tokens(const po::options_description& options,
                               const std::vector<std::string>& tokens);

}  // namespace gaitlab::python
