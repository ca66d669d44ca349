// The text of a cell or header line without its surrounding spaces, tabs
// and carriage return (CRLF files), for the readers of text tables.
#pragma once

#include <string_view>

namespace gaitlab {

inline std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

}  // namespace gaitlab
