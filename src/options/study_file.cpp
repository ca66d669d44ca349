#include "options/study_file.hpp"

#include <stdexcept>

#include "io/file_error.hpp"
#include "io/number_lists.hpp"
#include "options/differentiation_options.hpp"
#include "options/feedback_options.hpp"
#include "options/ini_sections.hpp"
#include "options/integrator_options.hpp"
#include "options/linear_options.hpp"
#include "options/option_error_text.hpp"

namespace gaitlab {

po::options_description study_section_options() {
  StudyDefinition d;
  d.replay.input = ReplayInput::sampled;  // a study's default: torques as measured
  po::options_description o("[study] section");
  o.add_options()("name", po::value<std::string>()->default_value(""), "label")(
      "plan", po::value<std::string>(), "output directory of gaitlab optimize")(
      "speed", po::value<double>(), "or: optimize the default problem at this speed first")(
      "levels", po::value<std::string>()->required(), "noise levels, comma-separated")(
      "trials", po::value<int>()->default_value(d.trials), "trials per arm and level")(
      "seed", seed_with_default(d.seed), "seed of every trial's stream")(
      "margin-before", number_with_default(d.margins.before),
      "s, the inverse side's record before the step (the model at rest)")(
      "margin-after", number_with_default(d.margins.after),
      "s, the record after touchdown (when the plan has a periodic continuation)")(
      "linear", po::value<std::string>()->default_value("off"),
      "on: each direct arm also gets the linear prediction (docs/sensitivity.md)");
  o.add(replay_options(d.replay, "Hz, sampling of torques (direct) and kinematics (inverse)"));
  o.add(linear_options());
  return o;
}

po::options_description study_arm_options() {
  const DirectPerturbation d;
  const InversePerturbation i;
  po::options_description o("[arm.NAME] sections");
  o.add_options()("side", po::value<std::string>()->required(), "direct or inverse")(
      "torque-noise", number_with_default(d.torque_noise),
      "direct: sigma_j = x level scale_j per sample")(
      "torque-cutoff", number_with_default(d.torque_cutoff),
      "direct: Hz, band-limit the noise (0: white)")(
      "torque-bias", number_with_default(d.torque_bias),
      "direct: constant per trial, sigma x level scale_j")(
      "torque-gain", number_with_default(d.torque_gain), "direct: gain 1 + x level e_j per trial")(
      "torque-units", po::value<std::string>()->default_value("relative"),
      "direct: scale_j = RMS of T_j (relative) or 1 N m (absolute)")(
      "model-error", number_with_default(d.model_error), "direct: parameters * (1 + x level e)")(
      "model-distribution", po::value<std::string>()->default_value("gaussian"),
      "gaussian or uniform")("initial-angle", number_with_default(d.initial_angle),
                             "direct: rad per unit level")(
      "initial-rate", number_with_default(d.initial_rate), "direct: rad/s per unit level")(
      "angle-noise", number_with_default(i.angle_noise), "inverse: sigma = x level scale")(
      "angle-units", po::value<std::string>()->default_value("relative"),
      "inverse: scale = RMS angle excursion (relative) or 1 deg (degrees)");
  o.add(differentiation_options(differentiation_name(i.method), false));
  o.add(feedback_options(false));
  o.add_options()("controller-model", po::value<std::string>()->default_value("plan"),
                  "direct, with feedback: the model the controller believes, plan or simulated "
                  "(the model-error arm's perturbed one)");
  return o;
}

namespace {

StudyArm arm_from(const std::string& name, const po::variables_map& vm) {
  StudyArm a;
  a.name = name;
  a.side = parsed(vm, "side", parse_study_side);
  DirectPerturbation& d = a.direct;
  d.torque_noise = vm["torque-noise"].as<double>();
  d.torque_cutoff = vm["torque-cutoff"].as<double>();
  d.torque_bias = vm["torque-bias"].as<double>();
  d.torque_gain = vm["torque-gain"].as<double>();
  const std::string units = vm["torque-units"].as<std::string>();
  require(units == "relative" || units == "absolute", "torque-units",
          "must be relative or absolute");
  d.torque_absolute = units == "absolute";
  d.model_error = vm["model-error"].as<double>();
  const std::string distribution = vm["model-distribution"].as<std::string>();
  require(distribution == "gaussian" || distribution == "uniform", "model-distribution",
          "must be gaussian or uniform");
  d.model_uniform = distribution == "uniform";
  d.initial_angle = vm["initial-angle"].as<double>();
  d.initial_rate = vm["initial-rate"].as<double>();
  InversePerturbation& i = a.inverse;
  i.angle_noise = vm["angle-noise"].as<double>();
  const std::string angle_units = vm["angle-units"].as<std::string>();
  require(angle_units == "relative" || angle_units == "degrees", "angle-units",
          "must be relative or degrees");
  i.angle_degrees = angle_units == "degrees";
  const DifferentiationChoice choice = differentiation_from(vm);
  require(choice.method.has_value(), "differentiate", "must name a method, not none");
  i.method = *choice.method;
  i.settings = choice.settings;
  d.feedback = feedback_settings_from(vm, false);
  const std::string controller = vm["controller-model"].as<std::string>();
  require(controller == "plan" || controller == "simulated", "controller-model",
          "must be plan or simulated");
  d.feedback.controller_knows_simulated_model = controller == "simulated";
  return a;
}

// A section's entries into vm and checked (required keys, types); errors
// name the file and the section.
po::variables_map read_section(const IniSections& ini, const std::string& section,
                               const po::options_description& options) {
  po::variables_map vm;
  ini.store(section, options, vm);
  try {
    po::notify(vm);
  } catch (const po::error& e) {
    throw FileError(ini.source() + ": [" + section + "] " + safe_what(e));
  }
  return vm;
}

// f(), its errors (a bad value: OptionError; a rule the study breaks)
// named with the file and the section.
template <typename F>
auto in_section(const IniSections& ini, const std::string& section, F&& f) {
  try {
    return f();
  } catch (const OptionError& e) {
    std::string message = e.what();
    if (message.rfind("--" + e.option(), 0) == 0) message.erase(0, 2);  // a key, not an option
    throw FileError(ini.source() + ": [" + section + "] " + message);
  } catch (const std::invalid_argument& e) {
    throw FileError(ini.source() + ": [" + section + "] " + e.what());
  }
}

}  // namespace

StudyFile load_study(const IniSections& ini, const std::string& default_name,
                     const StudyOverrides& overrides) {
  // Every section is one the study reads (issue 35, D8: "[arms.white]" was
  // ignored, and its arm with it).
  for (const std::string& section : ini.names("")) {
    if (section == "study" || section == "scan" || section.rfind("arm.", 0) == 0) continue;
    throw FileError(ini.source() + ": [" + section +
                    "]: not a section of a study file ([study], [arm.NAME], and [scan] for "
                    "gain-scan)");
  }
  const po::variables_map vm = read_section(ini, "study", study_section_options());
  StudyFile f;
  StudyDefinition& s = f.study;
  in_section(ini, "study", [&] {
    s.name = vm["name"].as<std::string>();
    if (s.name.empty()) s.name = default_name;
    s.levels = as_option_error(
        "levels", [&] { return parse_number_list(vm["levels"].as<std::string>(), "levels"); });
    s.trials = overrides.trials.value_or(vm["trials"].as<int>());
    s.seed = seed_from(vm, "seed");
    s.margins.before = vm["margin-before"].as<double>();
    s.margins.after = vm["margin-after"].as<double>();
    s.replay = replay_settings_from(vm);
    const std::string linear = vm["linear"].as<std::string>();
    require(linear == "on" || linear == "off", "linear", "must be on or off, not '" + linear + "'");
    s.linear = linear == "on";
    s.linear_settings = linear_settings_from(vm);
    s.sample_rate = s.replay.sample_rate;
    return 0;
  });
  for (const std::string& name : ini.names("arm.")) {
    const std::string section = "arm." + name;
    const po::variables_map arm = read_section(ini, section, study_arm_options());
    s.arms.push_back(in_section(ini, section, [&] { return arm_from(name, arm); }));
  }
  try {
    validate(s);
  } catch (const std::invalid_argument& e) {
    // validate() names the section as "study: ..." or "arm.NAME: ...".
    std::string message = e.what();
    const auto colon = message.find(": ");
    if (colon != std::string::npos)
      message = "[" + message.substr(0, colon) + "]" + message.substr(colon + 1);
    throw FileError(ini.source() + ": " + message);
  }
  if (overrides.plan) {
    f.plan.directory = *overrides.plan;
  } else {
    if (vm.count("plan") == vm.count("speed")) {
      throw FileError(ini.source() + ": [study] needs exactly one of plan and speed");
    }
    if (vm.count("plan")) f.plan.directory = vm["plan"].as<std::string>();
    if (vm.count("speed")) f.plan.speed = vm["speed"].as<double>();
  }
  return f;
}

StudyFile load_study_file(const std::filesystem::path& file, const StudyOverrides& overrides) {
  return load_study(IniSections::from_file(file), file.stem().string(), overrides);
}

po::options_description gain_scan_section_options() {
  const GainScanSettings d;
  po::options_description o("[scan] section");
  o.add_options()("omegas", po::value<std::string>()->required(),
                  "rad/s, the grid of natural frequencies, comma-separated, increasing")(
      "delays", po::value<std::string>()->default_value("0"),
      "s, feedback delays, comma-separated")("target", number_with_default(d.target_rate),
                                             "the violation rate the window admits")(
      "criterion", po::value<std::string>()->default_value(scan_criterion_name(d.criterion)),
      "what fails a trial: any_violation (any constraint event) or fall")(
      "bisection-steps", po::value<int>()->default_value(d.bisection_steps),
      "per window edge, each halving the bracket in ln omega")(
      "controller-model", po::value<std::string>()->default_value("plan"),
      "the model the controller believes: plan or simulated");
  o.add(feedback_options(false));
  return o;
}

GainScanFile load_gain_scan_file(const std::filesystem::path& file,
                                 const StudyOverrides& overrides) {
  const IniSections ini = IniSections::from_file(file);
  if (!ini.has("scan")) {
    throw FileError(file.string() + ": no [scan] section (the omegas and delays to scan)");
  }
  GainScanFile f{load_study(ini, file.stem().string(), overrides), {}};
  const po::variables_map vm = read_section(ini, "scan", gain_scan_section_options());
  GainScanSettings& s = f.scan;
  in_section(ini, "scan", [&] {
    s.feedback = feedback_settings_from(vm, false);
    s.omegas = as_option_error(
        "omegas", [&] { return parse_number_list(vm["omegas"].as<std::string>(), "omegas"); });
    s.delays = as_option_error(
        "delays", [&] { return parse_number_list(vm["delays"].as<std::string>(), "delays"); });
    s.target_rate = vm["target"].as<double>();
    s.criterion = parsed(vm, "criterion", parse_scan_criterion);
    s.bisection_steps = vm["bisection-steps"].as<int>();
    const std::string controller = vm["controller-model"].as<std::string>();
    require(controller == "plan" || controller == "simulated", "controller-model",
            "must be plan or simulated");
    s.feedback.controller_knows_simulated_model = controller == "simulated";
    validate(s);
    return 0;
  });
  return f;
}

}  // namespace gaitlab
