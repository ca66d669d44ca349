// gaitlab study: a sensitivity study described by an INI file (docs/studies.md).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>

#include "cli/config_file.hpp"
#include "cli/differentiation_options.hpp"
#include "cli/first_step_options.hpp"
#include "cli/integrator_options.hpp"
#include "experiments/study_files.hpp"
#include "io/numeric_csv.hpp"
#include "io/plan_file.hpp"
#include "optim/problem_presets.hpp"
#include "version.hpp"

namespace gaitlab::cli {
namespace {

// [study]: the plan, levels, trials, seed and the direct side's replay
// settings (the options of `gaitlab replay`).
po::options_description study_section() {
  const StudyDefinition d;
  po::options_description o("[study] section");
  o.add_options()("name", po::value<std::string>()->default_value(""), "label")(
      "plan", po::value<std::string>(), "output directory of gaitlab optimize")(
      "speed", po::value<double>(), "or: optimize the spec's first step at this speed first")(
      "levels", po::value<std::string>()->required(), "noise levels, comma-separated")(
      "trials", po::value<int>()->default_value(d.trials), "trials per arm and level")(
      "seed", po::value<std::uint64_t>()->default_value(d.seed), "seed of every trial's stream")(
      "fs", number_with_default(d.sample_rate), "Hz, sampling of torques and kinematics")(
      "margin-before", number_with_default(d.margins.before),
      "s, the inverse side's record before the step (the model at rest)")(
      "margin-after", number_with_default(d.margins.after),
      "s, the record after touchdown (the periodic continuation, or the plan continued)")(
      "input", po::value<std::string>()->default_value("sampled"),
      "direct torques: sampled or exact")("interp",
                                          po::value<std::string>()->default_value("cubic"),
                                          "sampled torques: zoh, linear, cubic")(
      "points", po::value<int>()->default_value(d.replay.output_points),
      "output samples of a replay");
  o.add(integrator_options()).add(event_options());
  return o;
}

// [arm.NAME]: one arm's side and perturbations.
po::options_description arm_section() {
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
  return o;
}

std::vector<double> parse_levels(const std::string& text) {
  std::vector<double> levels;
  std::stringstream items(text);
  for (std::string item; std::getline(items, item, ',');) {
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    const auto rest = item.find_first_not_of(" \t", used);
    if (used == 0 || rest != std::string::npos || !std::isfinite(v)) {
      throw std::invalid_argument("levels: '" + item + "' is not a number");
    }
    levels.push_back(v);
  }
  return levels;
}

StudyArm arm_from(const std::string& name, const po::variables_map& vm) {
  StudyArm a;
  a.name = name;
  a.side = parse_study_side(vm["side"].as<std::string>());
  DirectPerturbation& d = a.direct;
  d.torque_noise = vm["torque-noise"].as<double>();
  d.torque_cutoff = vm["torque-cutoff"].as<double>();
  d.torque_bias = vm["torque-bias"].as<double>();
  d.torque_gain = vm["torque-gain"].as<double>();
  const std::string units = vm["torque-units"].as<std::string>();
  if (units != "relative" && units != "absolute") {
    throw std::invalid_argument("arm." + name + ": torque-units must be relative or absolute");
  }
  d.torque_absolute = units == "absolute";
  d.model_error = vm["model-error"].as<double>();
  const std::string distribution = vm["model-distribution"].as<std::string>();
  if (distribution != "gaussian" && distribution != "uniform") {
    throw std::invalid_argument("arm." + name + ": model-distribution must be gaussian or uniform");
  }
  d.model_uniform = distribution == "uniform";
  d.initial_angle = vm["initial-angle"].as<double>();
  d.initial_rate = vm["initial-rate"].as<double>();
  InversePerturbation& i = a.inverse;
  i.angle_noise = vm["angle-noise"].as<double>();
  const std::string angle_units = vm["angle-units"].as<std::string>();
  if (angle_units != "relative" && angle_units != "degrees") {
    throw std::invalid_argument("arm." + name + ": angle-units must be relative or degrees");
  }
  i.angle_degrees = angle_units == "degrees";
  const DifferentiationChoice choice = differentiation_from(vm);
  if (!choice.method) {
    throw std::invalid_argument("arm." + name + ": differentiate must name a method, not none");
  }
  i.method = *choice.method;
  i.settings = choice.settings;
  return a;
}

// The arm sections of the file, in the order they appear.
std::vector<std::string> arm_names(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> names;
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line.compare(first, 5, "[arm.") != 0) continue;
    const auto close = line.find(']', first);
    if (close != std::string::npos) names.push_back(line.substr(first + 5, close - first - 5));
  }
  return names;
}

struct LoadedStudy {
  StudyDefinition study;
  Json plan_source;
  PlanFile plan;
};

// `plan_override` (the command line's --plan) replaces the file's plan or speed.
LoadedStudy load_study(const std::filesystem::path& file, const std::filesystem::path& out,
                       const std::optional<std::string>& plan_override) {
  po::variables_map vm;
  const po::options_description section = study_section();
  store_config_section(file, "study", section, vm);
  try {
    po::notify(vm);
  } catch (const po::error& e) {
    throw std::runtime_error(file.string() + ": [study] " + e.what());
  }
  StudyDefinition s;
  s.name = vm["name"].as<std::string>();
  if (s.name.empty()) s.name = file.stem().string();
  s.levels = parse_levels(vm["levels"].as<std::string>());
  s.trials = vm["trials"].as<int>();
  s.seed = vm["seed"].as<std::uint64_t>();
  s.sample_rate = vm["fs"].as<double>();
  s.margins.before = vm["margin-before"].as<double>();
  s.margins.after = vm["margin-after"].as<double>();
  s.replay.input = parse_replay_input(vm["input"].as<std::string>());
  s.replay.interpolation = parse_interpolation(vm["interp"].as<std::string>());
  s.replay.sample_rate = s.sample_rate;
  s.replay.output_points = vm["points"].as<int>();
  s.replay.integrator = integrator_settings_from(vm);
  s.replay.events = event_settings_from(vm);
  for (const std::string& name : arm_names(file)) {
    po::variables_map arm_vm;
    store_config_section(file, "arm." + name, arm_section(), arm_vm);
    try {
      po::notify(arm_vm);
    } catch (const po::error& e) {
      throw std::runtime_error(file.string() + ": [arm." + name + "] " + e.what());
    }
    s.arms.push_back(arm_from(name, arm_vm));
  }
  validate(s);

  if (plan_override) return {s, {{"plan", *plan_override}}, read_plan_file(*plan_override)};
  if (vm.count("plan") == vm.count("speed")) {
    throw std::invalid_argument(file.string() + ": [study] needs exactly one of plan and speed");
  }
  if (vm.count("plan")) {
    const std::string dir = vm["plan"].as<std::string>();
    return {s, {{"plan", dir}}, read_plan_file(dir)};
  }
  // Optimize first, with the optimizer's defaults (its default problem), into OUT/plan.
  FirstStepDefinition d = problem_preset(kDefaultProblem);
  d.speed = vm["speed"].as<double>();
  const FirstStepProblem problem(FiveLinkModel(), d);
  const auto began = std::chrono::steady_clock::now();
  const FirstStepSolution solution =
      solve_first_step(problem, SolverOptions{}, MultiStartSettings{});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  if (!is_feasible(solution.search.best.status)) {
    throw std::runtime_error(
        "the plan for v = " + std::to_string(d.speed) +
        " m/s is infeasible: " + worst_violation(problem, solution.search.best.x));
  }
  write_first_step_outputs(out / "plan", problem, solution, SolverOptions{}, MultiStartSettings{},
                           seconds, {{"made_by", "gaitlab study"}, {"speed", d.speed}});
  return {s, {{"speed", d.speed}, {"plan", (out / "plan").string()}}, read_plan_file(out / "plan")};
}

po::options_description options() {
  po::options_description o("gaitlab study FILE: a sensitivity study (docs/studies.md)");
  o.add_options()("file", po::value<std::string>()->required()->value_name("FILE"),
                  "the study's INI file")(
      "out", po::value<std::string>(), "output directory (default: results/ and the file's stem)")(
      "plan", po::value<std::string>()->value_name("DIR"),
      "the plan's directory (overrides the file's plan or speed)")(
      "trials", po::value<int>(), "trials per arm and level (overrides the file)")(
      "threads", po::value<unsigned>()->default_value(0), "threads (0: all cores)")(
      "shard", po::value<std::string>()->default_value("0/1"),
      "I/N: run the trials whose index % N == I (merge the parts with gaitlab merge)");
  return o;
}

// A progress line on stderr when it is a terminal, at most ten times a second.
class Progress {
 public:
  Progress() : enabled_(::isatty(STDERR_FILENO) == 1), began_(std::chrono::steady_clock::now()) {}
  void operator()(std::size_t done, std::size_t total) {
    if (!enabled_) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - began_).count();
    const double rate = done / std::max(elapsed, 1e-9);
    const int width = 30, filled = static_cast<int>(width * done / std::max<std::size_t>(total, 1));
    std::fprintf(stderr, "\r[%s%s] %zu/%zu trials, %.0f/s, %.1f s left ",
                 std::string(filled, '=').c_str(), std::string(width - filled, ' ').c_str(), done,
                 total, rate, (total - done) / std::max(rate, 1e-9));
    if (done == total) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  std::chrono::steady_clock::time_point began_, last_{};
  std::mutex mutex_;
};

int run(const po::variables_map& vm, const Context&) {
  const std::filesystem::path file = vm["file"].as<std::string>();
  const std::filesystem::path out = vm.count("out")
                                        ? std::filesystem::path(vm["out"].as<std::string>())
                                        : std::filesystem::path("results") / file.stem();
  LoadedStudy loaded = load_study(
      file, out, vm.count("plan") ? std::optional(vm["plan"].as<std::string>()) : std::nullopt);
  StudyDefinition& study = loaded.study;
  if (vm.count("trials")) study.trials = vm["trials"].as<int>();
  validate(study);
  RunSettings run;
  run.threads = vm["threads"].as<unsigned>();
  run.shard = parse_shard(vm["shard"].as<std::string>());
  Progress progress;
  run.progress = [&](std::size_t done, std::size_t total) { progress(done, total); };

  const auto began = std::chrono::steady_clock::now();
  const StudyContext context(FiveLinkModel(loaded.plan.model), loaded.plan.plan, study,
                             loaded.plan.continuation);
  const std::vector<TrialRecord> records = run_trials(context, run);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();

  write_trials_csv(out / "trials.csv", records);
  write_deviation_curves_csv(out / "deviation_curves.csv", records, study.replay.output_points);
  write_summary_csv(out / "summary.csv", summarize(records));
  const Json record = {
      {"gaitlab_version", kVersion},
      {"command", "study"},
      {"study_file", file.string()},
      {"study", study_json(study)},
      {"plan", loaded.plan_source},
      {"plan_tf", loaded.plan.plan.duration()},
      {"scales",
       {{"torque_rms_Nm",
         std::vector<double>(context.torque_rms().begin(), context.torque_rms().end())},
        {"angle_rms_rad", context.angle_rms()},
        {"plan_peak_torque_Nm", context.plan_peak_torque()},
        {"plan_joint_peak_torque_Nm",
         std::vector<double>(context.plan_joint_peak_torque().begin(),
                             context.plan_joint_peak_torque().end())}}},
      {"record",
       {{"samples", context.record().t.size()},
        {"step_samples", context.record().step_end - context.record().step_begin},
        {"before", context.record().before_source},
        {"after", context.record().after_source},
        {"interior", "the step's samples with " + format_double(kInteriorFraction) +
                         " tf <= t <= " + format_double(1 - kInteriorFraction) + " tf"}}},
      {"floors", study_floors_json(context)},
      {"run",
       {{"threads", run.threads},
        {"shard", std::to_string(run.shard.index) + "/" + std::to_string(run.shard.count)},
        {"trials", records.size()},
        {"wall_time_s", seconds},
        {"trials_per_second", records.size() / std::max(seconds, 1e-9)}}}};
  write_json_file(out / "study.json", record);
  std::printf("study %s: %zu trials (%zu arms x %zu levels x %d, shard %d/%d) in %.2f s, %.0f/s\n",
              study.name.c_str(), records.size(), study.arms.size(), study.levels.size(),
              study.trials, run.shard.index, run.shard.count, seconds,
              records.size() / std::max(seconds, 1e-9));
  std::printf("  wrote %s/{trials.csv, deviation_curves.csv, summary.csv, study.json}\n",
              out.c_str());
  return kExitOk;
}

}  // namespace

Command study_command() {
  return {"study", "a sensitivity study: Monte Carlo over perturbed torques, models, kinematics",
          options, run, "file"};
}

}  // namespace gaitlab::cli
