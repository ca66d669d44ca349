// Errors at the borders of the lab: an input file that is wrong (FileError:
// the message names the file, and the section, key or line; the command line
// exits 1), and the text of a Boost.Program_options error made safe to print.
#pragma once

#include <boost/program_options/errors.hpp>
#include <stdexcept>
#include <string>

namespace gaitlab {

class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// e.what(), except that Boost 1.74 loops for ever formatting a message
// whose option name or value contains a placeholder ("%value%"): such
// substitutions are printed with each '%' as the fullwidth sign U+FF05.
std::string safe_what(const boost::program_options::error& e);

}  // namespace gaitlab
