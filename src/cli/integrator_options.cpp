#include "cli/integrator_options.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace gaitlab::cli {
namespace {

constexpr double kRadPerDegree = std::numbers::pi / 180;

}  // namespace

po::options_description integrator_options() {
  const IntegratorSettings s;
  po::options_description o("Integrator (SUNDIALS ARKODE and CVODE; docs/direct.md)");
  o.add_options()("method", po::value<std::string>()->default_value(ode_method_name(s.method)),
                  "erk (ARKODE explicit Runge-Kutta), adams or bdf (CVODE)")(
      "table", po::value<std::string>()->default_value(erk_table_name(s.table)),
      "with erk: fehlberg78, dormand-prince45 or verner65")(
      "iteration", po::value<std::string>()->default_value(nonlinear_iteration_name(s.iteration)),
      "nonlinear solver: fixed-point or newton (dense, direct)")(
      "jacobian", po::value<std::string>()->default_value(jacobian_source_name(s.jacobian)),
      "with newton: analytic, or dq (CVODE's difference quotients)")(
      "rtol", number_with_default(s.rtol), "relative tolerance")(
      "atol", number_with_default(s.atol), "absolute tolerance (rad, rad/s); tighten it with rtol")(
      "max-steps", po::value<long>()->default_value(s.max_steps),
      "integrator steps per output interval")("max-step", number_with_default(s.max_step),
                                              "s, largest step (0: none)");
  return o;
}

po::options_description event_options() {
  const EventSettings e;
  po::options_description o("Events (constraint violations a run reports)");
  o.add_options()("scuff-depth", number_with_default(e.scuff_depth),
                  "m below ground before a foot scuff counts")(
      "toe", po::bool_switch(), "check the swing toe for scuffs too")(
      "hyperextension-deg", number_with_default(e.hyperextension / kRadPerDegree),
      "deg of knee hyperextension before it counts")(
      "tilt-deg", number_with_default(e.trunk_tilt / kRadPerDegree),
      "deg of trunk tilt from vertical")("fall-height", number_with_default(e.fall_height),
                                         "m, hip height below which the model has fallen")(
      "stop-on", po::value<std::string>()->default_value("fall"),
      "events that end the run, comma-separated (ankle_scuff, toe_scuff, "
      "stance_knee_hyperextension, swing_knee_hyperextension, trunk_tilt, fall), or none");
  return o;
}

IntegratorSettings integrator_settings_from(const po::variables_map& vm) {
  IntegratorSettings s;
  s.method = parse_ode_method(vm["method"].as<std::string>());
  s.table = parse_erk_table(vm["table"].as<std::string>());
  s.iteration = parse_nonlinear_iteration(vm["iteration"].as<std::string>());
  s.jacobian = parse_jacobian_source(vm["jacobian"].as<std::string>());
  s.rtol = vm["rtol"].as<double>();
  s.atol = vm["atol"].as<double>();
  s.max_steps = vm["max-steps"].as<long>();
  s.max_step = vm["max-step"].as<double>();
  if (!(s.rtol > 0) || !(s.atol > 0) || !std::isfinite(s.rtol) || !std::isfinite(s.atol))
    throw std::invalid_argument("--rtol and --atol must be positive and finite");
  if (s.max_steps < 1) throw std::invalid_argument("--max-steps must be at least 1");
  if (!(s.max_step >= 0)) throw std::invalid_argument("--max-step must not be negative");
  return s;
}

EventSettings event_settings_from(const po::variables_map& vm) {
  EventSettings e;
  e.scuff_depth = vm["scuff-depth"].as<double>();
  e.toe = vm["toe"].as<bool>();
  e.hyperextension = vm["hyperextension-deg"].as<double>() * kRadPerDegree;
  e.trunk_tilt = vm["tilt-deg"].as<double>() * kRadPerDegree;
  e.fall_height = vm["fall-height"].as<double>();
  for (double v : {e.scuff_depth, e.hyperextension, e.trunk_tilt, e.fall_height}) {
    if (!std::isfinite(v)) throw std::invalid_argument("event thresholds must be finite numbers");
  }
  e.stop_on.clear();
  const std::string list = vm["stop-on"].as<std::string>();
  if (list != "none") {
    std::stringstream items(list);
    for (std::string item; std::getline(items, item, ',');) {
      const EventKind kind = parse_event_kind(item);
      if (kind == EventKind::touchdown) {
        throw std::invalid_argument("--stop-on: touchdown always ends a replay; list the others");
      }
      e.stop_on.push_back(kind);
    }
  }
  return e;
}

}  // namespace gaitlab::cli
