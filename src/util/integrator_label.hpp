// The one label of an integrator's settings, for messages, tables and
// figures alike: "erk/TABLE", or a CVODE "METHOD/ITERATION" with Newton's
// Jacobian source, "bdf/newton (analytic)".
#pragma once

#include <string>

namespace gaitlab {

inline std::string integrator_label(const std::string& method, const std::string& table,
                                    const std::string& iteration, const std::string& jacobian) {
  if (method == "erk") return "erk/" + table;
  std::string label = method + "/" + iteration;
  if (iteration == "newton") label += " (" + jacobian + ")";
  return label;
}

}  // namespace gaitlab
