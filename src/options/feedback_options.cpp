#include "options/feedback_options.hpp"

#include <cmath>

#include "io/number_lists.hpp"
#include "model/units.hpp"

namespace gaitlab {

po::options_description feedback_options(bool with_seed) {
  const FeedbackSettings d;
  po::options_description o("Feedback around the plan (docs/feedback.md)");
  o.add_options()("feedback", po::value<std::string>()->default_value(feedback_law_name(d.law)),
                  "none (open loop), pd (per coordinate, scaled by the plan's mass matrix) or "
                  "computed_torque (the controller's inverse dynamics)")(
      "omega", number_with_default(d.omega), "rad/s, the loop's natural frequency")(
      "zeta", number_with_default(d.zeta), "the loop's damping ratio")(
      "delay", number_with_default(d.delay), "s, from the measured state to its torque (0 .. 1)")(
      "sensor-noise", number_with_default(d.angle_noise / kRadPerDeg),
      "deg, SD of the noise on each fed-back angle")(
      "sensor-rate-noise", number_with_default(d.rate_noise / kRadPerDeg),
      "deg/s, SD of the noise on each fed-back rate")(
      "sensor-rate", number_with_default(d.sensor_rate),
      "Hz, sensor noise samples (cubic between them)")(
      "torque-limit", number_with_default(d.torque_limit),
      "N m, |T_j| <= limit on the applied torques (0: none)")(
      "pd-mass", po::value<std::string>()->default_value("full"),
      "pd: gains from the plan's whole mass matrix (full) or its diagonal (diagonal: Kp = "
      "M_jj w^2; stiffer, docs/feedback.md)")(
      "kp", po::value<std::string>()->value_name("T1,T2,T3,T4,T6"),
      "pd: per-joint stiffness, N m/rad on each joint's own angle (instead of omega, zeta)")(
      "kd", po::value<std::string>()->value_name("T1,T2,T3,T4,T6"),
      "pd: per-joint damping, N m s/rad (with --kp)")(
      "loop-tolerance", number_with_default(d.tolerance_factor),
      "the closed loop's rtol and atol as multiples of the run's (100: the open loop's "
      "accuracy, docs/feedback.md)");
  if (with_seed)
    o.add_options()("sensor-seed", seed_with_default(d.seed), "seed of the sensor noise");
  return o;
}

FeedbackSettings feedback_settings_from(const po::variables_map& vm, bool with_seed) {
  FeedbackSettings s;
  s.law = parsed(vm, "feedback", parse_feedback_law);
  s.omega = vm["omega"].as<double>();
  s.zeta = vm["zeta"].as<double>();
  s.delay = vm["delay"].as<double>();
  s.angle_noise = vm["sensor-noise"].as<double>() * kRadPerDeg;
  s.rate_noise = vm["sensor-rate-noise"].as<double>() * kRadPerDeg;
  s.sensor_rate = vm["sensor-rate"].as<double>();
  if (with_seed) s.seed = seed_from(vm, "sensor-seed");
  s.torque_limit = vm["torque-limit"].as<double>();
  s.tolerance_factor = vm["loop-tolerance"].as<double>();
  for (const char* name : {"kp", "kd"}) {
    if (!vm.count(name)) continue;
    const std::vector<double> v =
        as_option_error(name, [&] { return parse_number_list(vm[name].as<std::string>(), name); });
    require(v.size() == 5, name, "needs five gains, T1,T2,T3,T4,T6");
    (std::string(name) == "kp" ? s.kp : s.kd) = Eigen::Map<const Vector5>(v.data());
  }
  const std::string mass = vm["pd-mass"].as<std::string>();
  require(mass == "full" || mass == "diagonal", "pd-mass", "must be full or diagonal");
  s.pd_diagonal = mass == "diagonal";
  require(!s.pd_diagonal || s.law == FeedbackLaw::pd, "pd-mass", "is pd's");
  require(!s.kp || s.law == FeedbackLaw::pd, "kp", "is pd's (per-joint gains)");
  require(!s.kd || s.kp, "kd", "needs --kp");
  require(std::isfinite(s.omega) && s.omega >= 0, "omega", "must be finite, not negative");
  require(std::isfinite(s.zeta) && s.zeta >= 0, "zeta", "must be finite, not negative");
  require(std::isfinite(s.delay) && s.delay >= 0 && s.delay <= 1, "delay", "must lie in [0, 1] s");
  require(std::isfinite(s.angle_noise) && s.angle_noise >= 0, "sensor-noise",
          "must be finite, not negative");
  require(std::isfinite(s.rate_noise) && s.rate_noise >= 0, "sensor-rate-noise",
          "must be finite, not negative");
  require(std::isfinite(s.sensor_rate) && s.sensor_rate > 0 && s.sensor_rate <= 1e5, "sensor-rate",
          "must lie in (0, 100000] Hz");
  require(std::isfinite(s.torque_limit) && s.torque_limit >= 0, "torque-limit",
          "must be finite, not negative (0: none)");
  require(std::isfinite(s.tolerance_factor) && s.tolerance_factor >= kMinToleranceFactor &&
              s.tolerance_factor <= kMaxToleranceFactor,
          "loop-tolerance", "must lie in [1e-4, 1e4]");
  const bool tuned = !vm["omega"].defaulted() || !vm["zeta"].defaulted() ||
                     !vm["delay"].defaulted() || !vm["sensor-noise"].defaulted() ||
                     !vm["sensor-rate-noise"].defaulted();
  require(s.law != FeedbackLaw::none || !tuned, "feedback",
          "is none: --omega, --zeta, --delay and the sensor noise need a law (pd or "
          "computed_torque)");
  return s;
}

}  // namespace gaitlab
