// The text of a Boost.Program_options error, made safe to print.
#pragma once

#include <boost/program_options/errors.hpp>
#include <string>

namespace gaitlab {

// e.what(), except that Boost 1.74 loops for ever formatting a message
// whose option name or value contains a placeholder ("%value%"): such
// substitutions are printed with each '%' as the fullwidth sign U+FF05.
std::string safe_what(const boost::program_options::error& e);

}  // namespace gaitlab
