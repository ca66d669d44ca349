#include "options/reproduction_options.hpp"

#include "io/number_lists.hpp"

namespace gaitlab {

po::options_description reproduction_options() {
  const ReproductionSettings d;
  po::options_description o(
      "gaitlab reproduce: the paper's case under every reading of its problem "
      "(docs/reproduction.md)");
  o.add_options()("speed", number_with_default(d.speed), "m/s")(
      "variants", po::value<std::string>()->default_value("spec"),
      "problem presets to solve, separated by spaces")(
      "starts", po::value<int>()->default_value(d.starts),
      "multi-start starts per solve (>= 2), doubled until the best is stable")(
      "max-starts", po::value<int>()->default_value(d.max_starts), "the doubling's limit")(
      "start-spread", number_with_default(d.spread),
      "random starts' offset, fraction of each range")("seed", seed_with_default(d.seed),
                                                       "seed of the random starts")(
      "threads", threads_with_default(d.threads), "threads (0: all cores)")(
      "bounds-variants", po::value<std::string>()->default_value(""),
      "presets re-solved in widened boxes")(
      "bounds-scales", po::value<std::string>()->default_value("1 2 4 8"),
      "box scale factors (docs/reproduction.md, \"Search bounds\")")(
      "fixed-tf-variants", po::value<std::string>()->default_value(""),
      "presets re-solved with tf held fixed")(
      "fixed-tf-values", po::value<std::string>()->default_value("0.5 0.61 0.7 0.8 1.0 1.2"),
      "s, the fixed durations")(
      "hip-bound-variants", po::value<std::string>()->default_value(""),
      "presets re-solved with the hip's path bound at each of hip-bound-values")(
      "hip-bound-values", po::value<std::string>()->default_value("0.8 0.85 0.9 0.95"),
      "the hip's path bounds, fractions of L1 + L2")(
      "torque-limit-variants", po::value<std::string>()->default_value(""),
      "presets re-solved with |T_j| <= each of torque-limit-values per kg on every joint")(
      "torque-limit-values", po::value<std::string>()->default_value("8 6 5 4 3.5 3 2.5 2 1.5"),
      "N m/kg, generous to tight (each solve also starts from the previous optimum)")(
      "foot-height-variants", po::value<std::string>()->default_value(""),
      "presets re-solved with the swing ankle and toe no higher than each of foot-height-values")(
      "foot-height-values", po::value<std::string>()->default_value("0.5 0.4 0.3 0.2"),
      "m, the swing foot's highest point")(
      "contact-variants", po::value<std::string>()->default_value(""),
      "presets re-solved with the stance foot on the ground (--contact on), at each of "
      "friction-values, then at each of foot-length-scales")(
      "friction-values", po::value<std::string>()->default_value("1.2 0.8 0.6 0.4"),
      "the friction coefficients mu of the contact scan (the model's foot), generous to tight")(
      "foot-length-scales", po::value<std::string>()->default_value("4 3 2 1"),
      "factors on the stance foot's heel0 and L0 (the model's mu), generous to tight")(
      "paper-era-variants", po::value<std::string>()->default_value(""),
      "presets run by a single Nelder-Mead simplex on a penalty")(
      "paper-era-evals", po::value<std::string>()->default_value("2000 5000 10000 20000 50000"),
      "evaluation budgets of those runs")("paper-era-start-tf",
                                          po::value<std::string>()->default_value("0.5 0.6 0.7"),
                                          "s, the durations those runs start from")(
      "paper-era-restarts", po::value<std::string>()->default_value("0"),
      "simplex restarts within each budget, one set of runs per value")(
      "min-hip-fraction", number_with_default(d.physical.min_hip_fraction),
      "a physical step keeps the hip above this fraction of L1 + L2")(
      "min-step-fraction", number_with_default(d.physical.min_step_fraction),
      "and lands the swing foot at least this fraction of L1 + L2 ahead");
  return o;
}

ReproductionSettings reproduction_settings_from(const po::variables_map& vm) {
  const auto words = [&](const char* option) {
    return parse_word_list(vm[option].as<std::string>());
  };
  const auto numbers = [&](const char* option) {
    return as_option_error(option, [&] {
      return parse_number_list(vm[option].as<std::string>(), std::string("--") + option);
    });
  };
  const auto integers = [&](const char* option) {
    return as_option_error(option, [&] {
      return parse_integer_list(vm[option].as<std::string>(), std::string("--") + option);
    });
  };
  ReproductionSettings s;
  s.speed = vm["speed"].as<double>();
  s.variants = words("variants");
  s.starts = vm["starts"].as<int>();
  s.max_starts = vm["max-starts"].as<int>();
  s.spread = vm["start-spread"].as<double>();
  s.seed = seed_from(vm, "seed");
  s.threads = threads_from(vm, "threads");
  s.bounds_variants = words("bounds-variants");
  s.bounds_scales = numbers("bounds-scales");
  s.fixed_tf_variants = words("fixed-tf-variants");
  s.fixed_tf_values = numbers("fixed-tf-values");
  s.hip_bound_variants = words("hip-bound-variants");
  s.hip_bound_values = numbers("hip-bound-values");
  s.torque_limit_variants = words("torque-limit-variants");
  s.torque_limit_values = numbers("torque-limit-values");
  s.foot_height_variants = words("foot-height-variants");
  s.foot_height_values = numbers("foot-height-values");
  s.contact_variants = words("contact-variants");
  s.friction_values = numbers("friction-values");
  s.foot_length_scales = numbers("foot-length-scales");
  s.paper_era_variants = words("paper-era-variants");
  s.paper_era_evaluations = integers("paper-era-evals");
  s.paper_era_start_tf = numbers("paper-era-start-tf");
  s.paper_era_restarts = integers("paper-era-restarts");
  s.physical.min_hip_fraction = vm["min-hip-fraction"].as<double>();
  s.physical.min_step_fraction = vm["min-step-fraction"].as<double>();
  validate(s);
  return s;
}

}  // namespace gaitlab
