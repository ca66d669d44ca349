#include "report/recorded_settings.hpp"

#include "util/integrator_label.hpp"

namespace gaitlab {

std::string recorded_integrator_label(const Json& integrator) {
  return integrator_label(
      integrator.at("method").get<std::string>(), integrator.value("table", std::string()),
      integrator.value("iteration", std::string()), integrator.value("jacobian", std::string()));
}

}  // namespace gaitlab
