#include "cli/first_step_options.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <stdexcept>

#include "io/first_step_summary.hpp"
#include "io/numeric_csv.hpp"
#include "io/trajectory_csv.hpp"
#include "optim/problem_presets.hpp"
#include "version.hpp"

namespace gaitlab::cli {
namespace {

double parse_number(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v)) {
    throw std::invalid_argument("--" + option + ": '" + text + "' is not a finite number");
  }
  return v;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t at; (at = text.find(separator, start)) != std::string::npos; start = at + 1) {
    parts.push_back(text.substr(start, at - start));
  }
  parts.push_back(text.substr(start));
  return parts;
}

std::string range_text(const Range& r) {
  return format_double(r.lower) + ":" + format_double(r.upper);
}

}  // namespace

Range parse_range(const std::string& text, const std::string& option) {
  const std::vector<std::string> parts = split(text, ':');
  if (parts.size() != 2) {
    throw std::invalid_argument("--" + option + ": '" + text + "' is not LOWER:UPPER");
  }
  const Range r{parse_number(parts[0], option), parse_number(parts[1], option)};
  if (r.lower > r.upper) {
    throw std::invalid_argument("--" + option + ": lower bound " + parts[0] +
                                " exceeds upper bound " + parts[1]);
  }
  return r;
}

std::vector<double> parse_steps(const std::string& text, const std::string& option) {
  const std::vector<std::string> parts = split(text, ':');
  if (parts.size() == 1) return {parse_number(parts[0], option)};
  if (parts.size() != 3) {
    throw std::invalid_argument("--" + option + ": '" + text + "' is not FIRST:LAST:STEP");
  }
  const double first = parse_number(parts[0], option), last = parse_number(parts[1], option),
               step = parse_number(parts[2], option);
  if (!(step > 0) || last < first) {
    throw std::invalid_argument("--" + option + ": need FIRST <= LAST and STEP > 0");
  }
  std::vector<double> values;
  // Index-based, with a half-step allowance for roundoff at the last value.
  const long count = static_cast<long>(std::floor((last - first) / step + 1e-9)) + 1;
  if (count > 10000) throw std::invalid_argument("--" + option + ": more than 10000 values");
  // Rounded to 12 significant digits, so that 1.0 + 13 * 0.1 is the 2.3 a
  // user types, not 2.3000000000000003 (the optimizer would see another speed).
  for (long i = 0; i < count; ++i) {
    const double v = first + i * step;
    const double scale = std::pow(10.0, 11 - std::floor(std::log10(std::abs(v) + 1e-300)));
    values.push_back(v == 0 ? 0.0 : std::round(v * scale) / scale);
  }
  return values;
}

po::options_description first_step_problem_options() {
  const FirstStepDefinition d;
  const SearchBounds& b = d.bounds;
  po::options_description o("First-step problem (docs/optimizer.md)");
  std::string presets;
  for (const ProblemPreset& p : problem_presets())
    presets += (presets.empty() ? "" : ", ") + std::string(p.name);
  o.add_options()("problem", po::value<std::string>()->default_value(kDefaultProblem),
                  ("named reading of the paper's problem (docs/reproduction.md); options given "
                   "explicitly override it: " +
                   presets)
                      .c_str())("speed", number_with_default(d.speed),
                                "desired hip speed at touchdown, m/s")(
      "fourier-terms", po::value<int>()->default_value(d.fourier_terms),
      "K, Fourier terms per joint")("intervals", po::value<int>()->default_value(d.intervals),
                                    "N, Simpson intervals (even); path constraints at every node")(
      "constraint-refinement", po::value<int>()->default_value(d.constraint_refinement),
      "path-constraint points per interval (1: the nodes only)")(
      "index", po::value<std::string>()->default_value(performance_index_name(d.index)),
      "performance index: torque_squared_per_distance, torque_squared, absolute_work_per_distance, "
      "torque_squared_per_duration, torque_squared_per_step_length")(
      "power-smoothing", number_with_default(d.power_smoothing),
      "W, smoothing of |power| in absolute_work_per_distance")(
      "touchdown", po::value<std::string>()->default_value(touchdown_name(d.touchdown)),
      "swing-ankle condition at tf: ankle_velocity, vertical_velocity, none")(
      "hip", po::value<std::string>()->default_value(hip_condition_name(d.hip)),
      "hip condition at tf: horizontal_speed, velocity_vector")(
      "clearance", po::value<std::string>()->default_value(clearance_name(d.clearance)),
      "swing-foot clearance: ankle, ankle_and_toe")("tf",
                                                    po::value<std::string>()->default_value("free"),
                                                    "step duration: free, or a fixed value in s")(
      "min-hip-travel", number_with_default(d.min_hip_travel), "m, least forward hip travel")(
      "zero-initial-accelerations", po::value<bool>()->default_value(d.zero_initial_accelerations),
      "hold thdd1..thdd4(0) at zero instead of leaving them free")(
      "hip-height-bound",
      po::value<std::string>()->default_value(hip_height_bound_name(d.hip_height_bound)),
      "hip height >= min-hip-height: none, touchdown, path")(
      "min-hip-height", number_with_default(d.min_hip_height),
      "fraction of the leg length L1 + L2, for hip-height-bound")(
      "steady-steps", po::value<int>()->default_value(d.steady_steps),
      "n steady steps of the periodic continuation (0: the first step alone)")(
      "steady-speed", po::value<std::string>()->default_value(steady_speed_name(d.steady_speed)),
      "constraint 1 in the steady step: mean (length / duration = v), least_squares")(
      "steady-speed-weight", number_with_default(d.steady_speed_weight),
      "weight of int (dX1/dt - v)^2 dt in the cost's numerator (least_squares)")(
      "constraint-tolerance", number_with_default(d.constraint_tolerance),
      "feasibility tolerance (m, rad, m/s)")(
      "tf-bounds", po::value<std::string>()->default_value(range_text(b.duration)),
      "s, LOWER:UPPER")(
      "angle-bounds-deg",
      po::value<std::string>()->default_value(
          range_text({b.terminal_angle.lower / kRadPerDeg, b.terminal_angle.upper / kRadPerDeg})),
      "deg, terminal angles th1..th4")(
      "rate-bounds", po::value<std::string>()->default_value(range_text(b.terminal_rate)),
      "rad/s, terminal rates (write --rate-bounds=-20:20)")(
      "accel-bounds", po::value<std::string>()->default_value(range_text(b.acceleration)),
      "rad/s^2, initial and terminal accelerations")(
      "fourier-bounds", po::value<std::string>()->default_value(range_text(b.fourier)),
      "rad, Fourier coefficients");
  o.add(model_options());
  return o;
}

po::options_description solver_options() {
  const SolverOptions s;
  const MultiStartSettings m;
  po::options_description o("Solver");
  o.add_options()("solver", po::value<std::string>()->default_value(algorithm_name(s.algorithm)),
                  "neldermead, sbplx, cobyla, slsqp")(
      "constraints",
      po::value<std::string>()->default_value(constraint_handling_name(s.constraints)),
      "for neldermead and sbplx: penalty (exact L1) or auglag")(
      "penalty-weight", number_with_default(s.penalty_weight),
      "per unit of violation, against the cost scaled to 1 at the start")(
      "restarts", po::value<int>()->default_value(s.restarts),
      "simplex restarts (neldermead, sbplx)")("starts", po::value<int>()->default_value(m.starts),
                                              "multi-start: the nominal start plus random ones")(
      "start-spread", number_with_default(m.spread),
      "random starts' offset, fraction of each range")(
      "seed", po::value<std::uint64_t>()->default_value(m.seed), "seed of the random starts")(
      "threads", po::value<unsigned>()->default_value(m.threads), "threads (0: all cores)")(
      "max-evals", po::value<int>()->default_value(s.max_evaluations),
      "evaluation limit per start")("max-time", number_with_default(s.max_seconds),
                                    "s per start (0: none)")(
      "xtol", number_with_default(s.xtol), "stop: step in the variables scaled to [0, 1]")(
      "ftol-rel", number_with_default(s.ftol_rel), "stop: relative change of the cost")(
      "initial-step", number_with_default(s.initial_step), "simplex size, fraction of each range");
  return o;
}

FirstStepDefinition first_step_definition_from(const po::variables_map& vm) {
  FirstStepDefinition d = problem_preset(vm["problem"].as<std::string>());
  // The preset's values stand unless the option was given (command line or config).
  const auto given = [&](const char* name) { return vm.count(name) != 0 && !vm[name].defaulted(); };
  const auto text = [&](const char* name) { return vm[name].as<std::string>(); };
  if (given("speed")) d.speed = vm["speed"].as<double>();
  if (given("fourier-terms")) d.fourier_terms = vm["fourier-terms"].as<int>();
  if (given("intervals")) d.intervals = vm["intervals"].as<int>();
  if (given("constraint-refinement"))
    d.constraint_refinement = vm["constraint-refinement"].as<int>();
  if (given("index")) d.index = parse_performance_index(text("index"));
  if (given("power-smoothing")) d.power_smoothing = vm["power-smoothing"].as<double>();
  if (given("touchdown")) d.touchdown = parse_touchdown(text("touchdown"));
  if (given("hip")) d.hip = parse_hip_condition(text("hip"));
  if (given("clearance")) d.clearance = parse_clearance(text("clearance"));
  if (given("tf")) {
    const std::string tf = text("tf");
    d.fixed_duration.reset();
    if (tf != "free") d.fixed_duration = parse_number(tf, "tf");
  }
  if (given("min-hip-travel")) d.min_hip_travel = vm["min-hip-travel"].as<double>();
  if (given("constraint-tolerance"))
    d.constraint_tolerance = vm["constraint-tolerance"].as<double>();
  if (given("zero-initial-accelerations")) {
    d.zero_initial_accelerations = vm["zero-initial-accelerations"].as<bool>();
  }
  if (given("hip-height-bound"))
    d.hip_height_bound = parse_hip_height_bound(text("hip-height-bound"));
  if (given("min-hip-height")) d.min_hip_height = vm["min-hip-height"].as<double>();
  if (given("steady-steps")) d.steady_steps = vm["steady-steps"].as<int>();
  if (given("steady-speed")) d.steady_speed = parse_steady_speed(text("steady-speed"));
  if (given("steady-speed-weight")) d.steady_speed_weight = vm["steady-speed-weight"].as<double>();
  if (given("tf-bounds")) d.bounds.duration = parse_range(text("tf-bounds"), "tf-bounds");
  if (given("angle-bounds-deg")) {
    const Range angle = parse_range(text("angle-bounds-deg"), "angle-bounds-deg");
    d.bounds.terminal_angle = {angle.lower * kRadPerDeg, angle.upper * kRadPerDeg};
  }
  if (given("rate-bounds"))
    d.bounds.terminal_rate = parse_range(text("rate-bounds"), "rate-bounds");
  if (given("accel-bounds"))
    d.bounds.acceleration = parse_range(text("accel-bounds"), "accel-bounds");
  if (given("fourier-bounds"))
    d.bounds.fourier = parse_range(text("fourier-bounds"), "fourier-bounds");
  return d;
}

SolverOptions solver_options_from(const po::variables_map& vm) {
  SolverOptions s;
  s.algorithm = parse_algorithm(vm["solver"].as<std::string>());
  s.constraints = parse_constraint_handling(vm["constraints"].as<std::string>());
  s.penalty_weight = vm["penalty-weight"].as<double>();
  s.restarts = vm["restarts"].as<int>();
  s.max_evaluations = vm["max-evals"].as<int>();
  s.max_seconds = vm["max-time"].as<double>();
  s.xtol = vm["xtol"].as<double>();
  s.ftol_rel = vm["ftol-rel"].as<double>();
  s.initial_step = vm["initial-step"].as<double>();
  const auto positive = [](double v, const char* name) {
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("--") + name + " must be positive");
  };
  positive(s.penalty_weight, "penalty-weight");
  positive(s.max_evaluations, "max-evals");
  positive(s.initial_step, "initial-step");
  if (s.restarts < 0) throw std::invalid_argument("--restarts must not be negative");
  if (!(s.max_seconds >= 0)) throw std::invalid_argument("--max-time must not be negative");
  if (!(s.xtol >= 0) || !(s.ftol_rel >= 0))
    throw std::invalid_argument("--xtol and --ftol-rel must not be negative");
  return s;
}

MultiStartSettings multistart_settings_from(const po::variables_map& vm) {
  MultiStartSettings m;
  m.starts = vm["starts"].as<int>();
  m.spread = vm["start-spread"].as<double>();
  m.seed = vm["seed"].as<std::uint64_t>();
  m.threads = vm["threads"].as<unsigned>();
  if (m.starts < 1) throw std::invalid_argument("--starts must be at least 1");
  if (!(m.spread >= 0) || m.spread > 1)
    throw std::invalid_argument("--start-spread must be in 0..1");
  return m;
}

Json options_json(const po::variables_map& vm) {
  Json j = Json::object();
  for (const auto& [name, value] : vm) {
    const boost::any& v = value.value();
    if (const auto* d = boost::any_cast<double>(&v))
      j[name] = *d;
    else if (const auto* i = boost::any_cast<int>(&v))
      j[name] = *i;
    else if (const auto* u = boost::any_cast<unsigned>(&v))
      j[name] = *u;
    else if (const auto* u64 = boost::any_cast<std::uint64_t>(&v))
      j[name] = *u64;
    else if (const auto* s = boost::any_cast<std::string>(&v))
      j[name] = *s;
    else if (const auto* b = boost::any_cast<bool>(&v))
      j[name] = *b;
  }
  return j;
}

void write_first_step_outputs(const std::filesystem::path& out, const FirstStepProblem& problem,
                              const FirstStepSolution& solution, const SolverOptions& solver,
                              const MultiStartSettings& starts, double seconds, Json config,
                              int samples) {
  WalkingPlan plan = walking_plan(problem, solution.search.best.x, samples);
  GaitColumns gait = gait_columns(problem.model(), plan.samples);
  write_trajectory_csv(out / "trajectory.csv", plan.samples,
                       {{"X1", std::move(gait.X1)},
                        {"X2", std::move(gait.X2)},
                        {"Y1", std::move(gait.Y1)},
                        {"Ytoe", std::move(gait.toe_height)},
                        {"step", std::move(plan.step)},
                        {"stance_leg", std::move(plan.stance_leg)},
                        {"stance_x", std::move(plan.stance_x)}});
  Json summary = {
      {"gaitlab_version", kVersion}, {"command", "optimize"}, {"config", std::move(config)}};
  summary.update(first_step_summary(problem, solution, solver, starts, seconds));
  write_json_file(out / "summary.json", summary);
}

}  // namespace gaitlab::cli
