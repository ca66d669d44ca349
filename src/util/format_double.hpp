// The shortest decimal text of a double, shared by every layer that puts a
// number into a message or a file ("2.3", not "2.2999999999999998").
#pragma once

#include <charconv>
#include <string>

namespace gaitlab {

// The shortest decimal text that parses back to exactly v.
inline std::string format_double(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace gaitlab
