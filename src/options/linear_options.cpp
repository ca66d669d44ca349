#include "options/linear_options.hpp"

namespace gaitlab {

po::options_description linear_options() {
  const LinearSettings d;
  po::options_description o("Linear theory (docs/sensitivity.md)");
  o.add_options()("linear-method",
                  po::value<std::string>()->default_value(ode_method_name(d.integrator.method)),
                  "CVODES method of the variational equations: adams or bdf (newton iteration)")(
      "linear-rtol", number_with_default(d.integrator.rtol),
      "relative tolerance of the state and its sensitivities")(
      "linear-atol", number_with_default(d.integrator.atol), "absolute tolerance")(
      "linear-substeps", po::value<int>()->default_value(d.substeps),
      "fine intervals per torque sample for the noise's propagation")(
      "linear-draws", po::value<int>()->default_value(d.draws),
      "draws of the predicted Gaussian for the deviation's quantiles")(
      "linear-seed", seed_with_default(d.seed), "seed of those draws");
  return o;
}

LinearSettings linear_settings_from(const po::variables_map& vm) {
  LinearSettings s;
  s.integrator.method = parsed(vm, "linear-method", parse_ode_method);
  require(s.integrator.method != OdeMethod::erk, "linear-method",
          "must be adams or bdf (CVODES integrates the sensitivities)");
  s.integrator.iteration = NonlinearIteration::newton;
  s.integrator.rtol = vm["linear-rtol"].as<double>();
  s.integrator.atol = vm["linear-atol"].as<double>();
  require(s.integrator.rtol > 0 && s.integrator.rtol < 1, "linear-rtol", "must lie in (0, 1)");
  require(s.integrator.atol > 0, "linear-atol", "must be positive");
  s.substeps = vm["linear-substeps"].as<int>();
  require(s.substeps >= 1 && s.substeps <= 100, "linear-substeps", "must be in 1 .. 100");
  s.draws = vm["linear-draws"].as<int>();
  require(s.draws >= 10 && s.draws <= 1'000'000, "linear-draws", "must be in 10 .. 1000000");
  s.seed = seed_from(vm, "linear-seed");
  return s;
}

}  // namespace gaitlab
