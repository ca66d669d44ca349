#include "options/integrator_options.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "model/units.hpp"

namespace gaitlab {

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
      "hyperextension-deg", number_with_default(e.hyperextension / kRadPerDeg),
      "deg of knee hyperextension before it counts")(
      "tilt-deg", number_with_default(e.trunk_tilt / kRadPerDeg),
      "deg of trunk tilt from vertical")("fall-height", number_with_default(e.fall_height),
                                         "m, hip height below which the model has fallen")(
      "contact-events", po::value<bool>()->default_value(e.contact),
      "report the stance foot's contact events: heel_rise, toe_lift, lift_off, slip")(
      "pressure-margin", number_with_default(e.pressure_margin),
      "m the centre of pressure may pass the heel or the toe before a roll counts")(
      "friction-margin", number_with_default(e.friction_margin),
      "friction needed above the model's mu before a slip counts")(
      "lift-off-force", number_with_default(e.lift_off_force),
      "body weights: Fy below this is a lift-off")(
      "early-touchdown-window", number_with_default(e.early_touchdown_window),
      "fraction of a planned step before its touchdown in which a scuff is an early touchdown "
      "(the step's end, not a violation)")(
      "stop-on", po::value<std::string>()->default_value("fall"),
      "events that end the run, comma-separated (ankle_scuff, toe_scuff, "
      "stance_knee_hyperextension, swing_knee_hyperextension, trunk_tilt, fall, heel_rise, "
      "toe_lift, lift_off, slip), or none; an early touchdown always ends it");
  return o;
}

IntegratorSettings integrator_settings_from(const po::variables_map& vm) {
  IntegratorSettings s;
  s.method = parsed(vm, "method", parse_ode_method);
  s.table = parsed(vm, "table", parse_erk_table);
  s.iteration = parsed(vm, "iteration", parse_nonlinear_iteration);
  s.jacobian = parsed(vm, "jacobian", parse_jacobian_source);
  s.rtol = vm["rtol"].as<double>();
  s.atol = vm["atol"].as<double>();
  s.max_steps = vm["max-steps"].as<long>();
  s.max_step = vm["max-step"].as<double>();
  // Tolerances a run can meet and that still bound its error (issue 35,
  // D7: atol = 1e300 reached the integrator as ARK_RHSFUNC_FAIL): rtol from
  // a few ulps to 10 %, atol (rad, rad/s) up to 1.
  require(s.rtol >= 1e-15 && s.rtol <= 0.1, "rtol", "must be in 1e-15 .. 0.1");
  require(s.atol >= 1e-20 && s.atol <= 1, "atol", "must be in 1e-20 .. 1 (rad, rad/s)");
  require(s.max_steps >= 1, "max-steps", "must be at least 1");
  require(s.max_step >= 0 && std::isfinite(s.max_step), "max-step", "must be finite, not negative");
  return s;
}

EventSettings event_settings_from(const po::variables_map& vm) {
  EventSettings e;
  e.scuff_depth = vm["scuff-depth"].as<double>();
  e.toe = vm["toe"].as<bool>();
  e.hyperextension = vm["hyperextension-deg"].as<double>() * kRadPerDeg;
  e.trunk_tilt = vm["tilt-deg"].as<double>() * kRadPerDeg;
  e.fall_height = vm["fall-height"].as<double>();
  // Each a margin beyond its constraint (docs/direct.md, "Events"): not
  // negative (issue 35, D8), and within what the posture can reach.
  require(std::isfinite(e.scuff_depth) && e.scuff_depth >= 0 && e.scuff_depth <= 10, "scuff-depth",
          "must be in 0 .. 10 m");
  require(std::isfinite(e.hyperextension) && e.hyperextension >= 0 &&
              e.hyperextension <= std::numbers::pi,
          "hyperextension-deg", "must be in 0 .. 180 deg");
  require(std::isfinite(e.trunk_tilt) && e.trunk_tilt >= 0 && e.trunk_tilt <= std::numbers::pi,
          "tilt-deg", "must be in 0 .. 180 deg");
  require(std::isfinite(e.fall_height) && std::abs(e.fall_height) <= 100, "fall-height",
          "must be in -100 .. 100 m");
  e.contact = vm["contact-events"].as<bool>();
  e.pressure_margin = vm["pressure-margin"].as<double>();
  e.friction_margin = vm["friction-margin"].as<double>();
  e.lift_off_force = vm["lift-off-force"].as<double>();
  e.early_touchdown_window = vm["early-touchdown-window"].as<double>();
  require(std::isfinite(e.pressure_margin) && e.pressure_margin >= 0 && e.pressure_margin <= 1,
          "pressure-margin", "must be in 0 .. 1 m");
  require(std::isfinite(e.friction_margin) && e.friction_margin >= 0 && e.friction_margin <= 10,
          "friction-margin", "must be in 0 .. 10");
  require(std::isfinite(e.lift_off_force) && e.lift_off_force >= 0 && e.lift_off_force < 1,
          "lift-off-force", "must be a fraction of body weight in [0, 1)");
  require(std::isfinite(e.early_touchdown_window) && e.early_touchdown_window >= 0 &&
              e.early_touchdown_window < 1,
          "early-touchdown-window", "must be a fraction of the step in [0, 1)");
  e.stop_on.clear();
  const std::string list = vm["stop-on"].as<std::string>();
  require(!list.empty(), "stop-on", "must list events, or say none");
  if (list != "none") {
    std::stringstream items(list);
    for (std::string item; std::getline(items, item, ',');) {
      const EventKind kind = for_option("stop-on", [&] { return parse_event_kind(item); });
      if (kind == EventKind::touchdown || kind == EventKind::early_touchdown) {
        throw OptionError("stop-on",
                          "--stop-on: " + item + " always ends a replay; list the others");
      }
      e.stop_on.push_back(kind);
    }
  }
  return e;
}

po::options_description replay_options(const ReplaySettings& d, const std::string& fs_help) {
  po::options_description o("Torque input");
  o.add_options()("input", po::value<std::string>()->default_value(replay_input_name(d.input)),
                  "exact (the plan's inverse dynamics at every step) or sampled")(
      "fs", number_with_default(d.sample_rate), fs_help.c_str())(
      "interp", po::value<std::string>()->default_value(interpolation_name(d.interpolation)),
      "sampled torques between samples: zoh, linear, cubic")(
      "points", po::value<int>()->default_value(d.output_points), "output samples over [0, tf]");
  o.add(integrator_options()).add(event_options());
  return o;
}

ReplaySettings replay_settings_from(const po::variables_map& vm) {
  ReplaySettings s;
  s.input = parsed(vm, "input", parse_replay_input);
  s.sample_rate = vm["fs"].as<double>();
  // 100 kHz: ten times a force plate's rate; over the longest plan (100 s)
  // 10^7 torque samples, the sampler's limit.
  require(s.sample_rate > 0 && s.sample_rate <= 1e5, "fs", "must lie in (0, 100000] Hz");
  s.interpolation = parsed(vm, "interp", parse_interpolation);
  s.output_points = vm["points"].as<int>();
  require(s.output_points >= 2 && s.output_points <= 1'000'000, "points",
          "must be in 2 .. 1000000");
  s.integrator = integrator_settings_from(vm);
  s.events = event_settings_from(vm);
  return s;
}

}  // namespace gaitlab
