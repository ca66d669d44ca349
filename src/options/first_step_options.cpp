#include "options/first_step_options.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "io/number_lists.hpp"
#include "io/numeric_csv.hpp"
#include "optim/problem_presets.hpp"

namespace gaitlab {
namespace {

std::string range_text(const Range& r) {
  return format_double(r.lower) + ":" + format_double(r.upper);
}

// A range option "LOWER:UPPER", its errors naming the option.
Range range_option(const po::variables_map& vm, const std::string& option) {
  try {
    const NumberRange r = parse_number_range(vm[option].as<std::string>(), "--" + option);
    return {r.lower, r.upper};
  } catch (const std::invalid_argument& e) {
    throw OptionError(option, e.what());
  }
}

// An option that is a number or `word` (empty then), its errors naming it.
std::optional<double> number_or_word(const po::variables_map& vm, const std::string& option,
                                     const char* word) {
  const std::string text = vm[option].as<std::string>();
  if (text == word) return std::nullopt;
  try {
    return parse_number(text, "--" + option);
  } catch (const std::invalid_argument& e) {
    throw OptionError(option, e.what());
  }
}

}  // namespace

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
                      .c_str())("speed", number_with_default(problem_preset(kDefaultProblem).speed),
                                "desired hip speed at touchdown, m/s (default: the --problem's: "
                                "1.8 for physiological*, the paper's 2.3 for the others)")(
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
      "rad, Fourier coefficients")(
      "torque-limit", po::value<std::string>()->default_value("none"),
      "|T_j| <= limit along the path and at both ends: none, one value for every joint, or five "
      "in T order T1,T2,T3,T4,T6 (units: --torque-limit-unit)")(
      "torque-limit-unit", po::value<std::string>()->default_value("N_m_per_kg"),
      "of --torque-limit: N_m_per_kg (of the model's mass) or N_m")(
      "max-foot-height", po::value<std::string>()->default_value("none"),
      "m, highest point of the swing ankle and toe on the path, or none")(
      "swing-thigh-range-deg", po::value<std::string>()->default_value("none"),
      "deg, LOWER:UPPER of the swing thigh's angle th3 on the path (90 vertical, 180 horizontal "
      "forward), or none")(
      "contact", po::value<std::string>()->default_value("preset"),
      "the stance foot on the ground: on (Fy >= its minimum, the centre of pressure within the "
      "foot, |Fx| <= mu Fy on the path and at both ends), off, or preset (the --problem's: on "
      "for physiological*)")("min-normal-force",
                             number_with_default(ContactBounds{}.min_normal_force),
                             "body weights, least Fy with --contact")(
      "mu", po::value<double>()->value_name("MU"),
      "friction coefficient of foot and ground (default: the model's mu, 0.6)")(
      "heel-length", po::value<double>()->value_name("M"),
      "m, each foot from the ankle back to the heel (default: the model's heel0, 0.05)")(
      "toe-length", po::value<double>()->value_name("M"),
      "m, each foot from the ankle forward to the toe (default: the model's L0, 0.20)");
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
      "for neldermead and sbplx: penalty (exact L1) or auglag; for neldermead also "
      "continuation (a rising quadratic penalty, adaptive simplex)")(
      "penalty-weight", number_with_default(s.penalty_weight),
      "per unit of violation, against the cost scaled to 1 at the start")(
      "restarts", po::value<int>()->default_value(s.restarts),
      "simplex restarts (neldermead, sbplx)")("starts", po::value<int>()->default_value(m.starts),
                                              "multi-start: the nominal start plus random ones")(
      "start-spread", number_with_default(m.spread),
      "random starts' offset, fraction of each range")("seed", seed_with_default(m.seed),
                                                       "seed of the random starts")(
      "threads", threads_with_default(m.threads), "threads (0: all cores)")(
      "max-evals", po::value<int>()->default_value(s.max_evaluations),
      "evaluation limit per start")("max-time", number_with_default(s.max_seconds),
                                    "s per start (0: none)")(
      "xtol", number_with_default(s.xtol), "stop: step in the variables scaled to [0, 1]")(
      "ftol-rel", number_with_default(s.ftol_rel), "stop: relative change of the cost")(
      "initial-step", number_with_default(s.initial_step), "simplex size, fraction of each range");
  return o;
}

FirstStepDefinition first_step_definition_from(const po::variables_map& vm) {
  FirstStepDefinition d = parsed(vm, "problem", problem_preset);
  // The preset's values stand unless the option was given (command line or config).
  const auto given = [&](const char* name) { return vm.count(name) != 0 && !vm[name].defaulted(); };
  const auto text = [&](const char* name) { return vm[name].as<std::string>(); };
  if (given("speed")) d.speed = vm["speed"].as<double>();
  if (given("fourier-terms")) d.fourier_terms = vm["fourier-terms"].as<int>();
  if (given("intervals")) d.intervals = vm["intervals"].as<int>();
  if (given("constraint-refinement"))
    d.constraint_refinement = vm["constraint-refinement"].as<int>();
  if (given("index")) d.index = parsed(vm, "index", parse_performance_index);
  if (given("power-smoothing")) d.power_smoothing = vm["power-smoothing"].as<double>();
  if (given("touchdown")) d.touchdown = parsed(vm, "touchdown", parse_touchdown);
  if (given("hip")) d.hip = parsed(vm, "hip", parse_hip_condition);
  if (given("clearance")) d.clearance = parsed(vm, "clearance", parse_clearance);
  if (given("tf")) d.fixed_duration = number_or_word(vm, "tf", "free");
  if (given("min-hip-travel")) d.min_hip_travel = vm["min-hip-travel"].as<double>();
  if (given("constraint-tolerance"))
    d.constraint_tolerance = vm["constraint-tolerance"].as<double>();
  if (given("zero-initial-accelerations")) {
    d.zero_initial_accelerations = vm["zero-initial-accelerations"].as<bool>();
  }
  if (given("hip-height-bound"))
    d.hip_height_bound = parsed(vm, "hip-height-bound", parse_hip_height_bound);
  if (given("min-hip-height")) d.min_hip_height = vm["min-hip-height"].as<double>();
  if (given("steady-steps")) d.steady_steps = vm["steady-steps"].as<int>();
  if (given("steady-speed")) d.steady_speed = parsed(vm, "steady-speed", parse_steady_speed);
  if (given("steady-speed-weight")) d.steady_speed_weight = vm["steady-speed-weight"].as<double>();
  if (given("tf-bounds")) d.bounds.duration = range_option(vm, "tf-bounds");
  if (given("angle-bounds-deg")) {
    const Range angle = range_option(vm, "angle-bounds-deg");
    d.bounds.terminal_angle = {angle.lower * kRadPerDeg, angle.upper * kRadPerDeg};
  }
  if (given("rate-bounds")) d.bounds.terminal_rate = range_option(vm, "rate-bounds");
  if (given("accel-bounds")) d.bounds.acceleration = range_option(vm, "accel-bounds");
  if (given("fourier-bounds")) d.bounds.fourier = range_option(vm, "fourier-bounds");
  if (given("torque-limit")) {
    const std::string limit = text("torque-limit");
    d.torque_limits.reset();
    if (limit != "none") {
      std::vector<double> v;
      try {
        v = parse_number_list(limit, "--torque-limit");
      } catch (const std::invalid_argument& e) {
        throw OptionError("torque-limit", e.what());
      }
      require(v.size() == 1 || v.size() == 5, "torque-limit",
              "needs one value or five (T1,T2,T3,T4,T6), not " + std::to_string(v.size()));
      TorqueLimits t;
      for (Eigen::Index j = 0; j < 5; ++j) t.limit(j) = v[v.size() == 1 ? 0 : j];
      d.torque_limits = t;
    }
  }
  // Checked whether or not a limit is given (issue 35, D8: a bogus unit
  // passed when it had nothing to apply to).
  const std::string unit = text("torque-limit-unit");
  require(unit == "N_m_per_kg" || unit == "N_m", "torque-limit-unit",
          "must be N_m_per_kg or N_m, not '" + unit + "'");
  if (d.torque_limits && given("torque-limit-unit")) {
    d.torque_limits->per_kg = unit == "N_m_per_kg";
  } else if (d.torque_limits && given("torque-limit")) {
    d.torque_limits->per_kg = true;  // the option's default unit
  }
  if (given("max-foot-height")) d.max_foot_height = number_or_word(vm, "max-foot-height", "none");
  if (given("swing-thigh-range-deg")) {
    d.swing_thigh_range.reset();
    if (text("swing-thigh-range-deg") != "none") {
      const Range r = range_option(vm, "swing-thigh-range-deg");
      d.swing_thigh_range = Range{r.lower * kRadPerDeg, r.upper * kRadPerDeg};
    }
  }
  if (given("contact")) {
    const std::string contact = text("contact");
    require(contact == "on" || contact == "off" || contact == "preset", "contact",
            "must be on, off or preset, not '" + contact + "'");
    if (contact == "on" && !d.contact) d.contact = ContactBounds{};
    if (contact == "off") d.contact.reset();
  }
  if (given("min-normal-force")) {
    const double f = vm["min-normal-force"].as<double>();
    require(f >= 0 && f < 1, "min-normal-force", "must be a fraction of body weight in [0, 1)");
    if (d.contact) d.contact->min_normal_force = f;
  }
  require(d.intervals <= 10000, "intervals", "must be at most 10000");
  require(d.fourier_terms <= 50, "fourier-terms", "must be at most 50");
  if (d.fixed_duration) {
    require(*d.fixed_duration >= d.bounds.duration.lower &&
                *d.fixed_duration <= d.bounds.duration.upper,
            "tf",
            "must lie within --tf-bounds " + range_text(d.bounds.duration) + " s, not " +
                format_double(*d.fixed_duration));
  }
  return d;
}

FiveLinkModel with_foot_options(const po::variables_map& vm, const FiveLinkModel& model) {
  ModelParameters p = model.parameters();
  const auto option = [&](const char* name, double lower, double upper) {
    const double v = vm[name].as<double>();
    require(std::isfinite(v) && v >= lower && v <= upper, name,
            "must be in " + format_double(lower) + " .. " + format_double(upper) + ", not " +
                format_double(v));
    return v;
  };
  if (vm.count("mu")) p.mu = option("mu", 1e-3, 10);
  if (vm.count("heel-length")) p.heel0 = p.heel5 = option("heel-length", 0, 1);
  if (vm.count("toe-length")) p.L0 = p.L5 = option("toe-length", 1e-3, 1);
  return FiveLinkModel(p);
}

SolverOptions solver_options_from(const po::variables_map& vm) {
  SolverOptions s;
  s.algorithm = parsed(vm, "solver", parse_algorithm);
  s.constraints = parsed(vm, "constraints", parse_constraint_handling);
  s.penalty_weight = vm["penalty-weight"].as<double>();
  s.restarts = vm["restarts"].as<int>();
  s.max_evaluations = vm["max-evals"].as<int>();
  s.max_seconds = vm["max-time"].as<double>();
  s.xtol = vm["xtol"].as<double>();
  s.ftol_rel = vm["ftol-rel"].as<double>();
  s.initial_step = vm["initial-step"].as<double>();
  const auto positive = [](double v, const char* name) {
    require(v > 0 && std::isfinite(v), name, "must be positive");
  };
  positive(s.penalty_weight, "penalty-weight");
  positive(s.max_evaluations, "max-evals");
  positive(s.initial_step, "initial-step");
  require(s.restarts >= 0, "restarts", "must not be negative");
  require(s.max_seconds >= 0, "max-time", "must not be negative");
  require(s.xtol >= 0, "xtol", "must not be negative");
  require(s.ftol_rel >= 0, "ftol-rel", "must not be negative");
  return s;
}

MultiStartSettings multistart_settings_from(const po::variables_map& vm) {
  MultiStartSettings m;
  m.starts = vm["starts"].as<int>();
  m.spread = vm["start-spread"].as<double>();
  m.seed = seed_from(vm, "seed");
  m.threads = threads_from(vm, "threads");
  // 10^4 starts of the largest problem is a day's work: beyond is a typo.
  require(m.starts >= 1 && m.starts <= 10000, "starts", "must be in 1 .. 10000");
  require(m.spread >= 0 && m.spread <= 1, "start-spread", "must be in 0..1");
  return m;
}

}  // namespace gaitlab
