// Errors at the borders of the lab: an input file that is wrong (FileError:
// the message names the file, and the section, key or line; the command line
// exits 1).
#pragma once

#include <stdexcept>
#include <string>

namespace gaitlab {

class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gaitlab
