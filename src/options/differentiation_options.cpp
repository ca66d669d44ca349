#include "options/differentiation_options.hpp"

#include <cmath>
#include <stdexcept>

namespace gaitlab {

po::options_description differentiation_options(const std::string& default_method,
                                                bool allow_none) {
  const DifferentiationSettings d;
  po::options_description o("Differentiation (docs/studies.md, \"Differentiators\")");
  o.add_options()("differentiate", po::value<std::string>()->default_value(default_method),
                  allow_none ? "none (the file's thd*, thdd*), or estimate them from uniformly "
                               "sampled th*: central, butterworth, savgol, spline"
                             : "central, butterworth, savgol, spline")(
      "cutoff", number_with_default(d.cutoff), "Hz, Butterworth cutoff")(
      "savgol-window", po::value<int>()->default_value(d.savgol_window), "samples, odd")(
      "savgol-order", po::value<int>()->default_value(d.savgol_order), "polynomial degree")(
      "end-extension", po::value<int>()->default_value(d.end_extension),
      "butterworth: samples added at each end (0: none)")(
      "end-fit", po::value<int>()->default_value(d.end_fit),
      "samples the end extension's quadratic is fitted to")(
      "spline-order", po::value<std::string>()->default_value(spline_order_name(d.spline.order)),
      "spline: quintic (GCVSPL's reference) or cubic")(
      "spline-criterion",
      po::value<std::string>()->default_value(spline_criterion_name(d.spline.criterion)),
      "spline: gcv, variance (the known noise variance) or fixed (spline-lambda)")(
      "spline-lambda", number_with_default(d.spline.lambda),
      "spline, fixed: s^(2m-1), the penalty's weight");
  return o;
}

DifferentiationChoice differentiation_from(const po::variables_map& vm) {
  DifferentiationChoice c;
  const std::string method = vm["differentiate"].as<std::string>();
  if (method != "none") c.method = parsed(vm, "differentiate", parse_differentiation);
  DifferentiationSettings& s = c.settings;
  s.cutoff = vm["cutoff"].as<double>();
  s.savgol_window = vm["savgol-window"].as<int>();
  s.savgol_order = vm["savgol-order"].as<int>();
  s.end_extension = vm["end-extension"].as<int>();
  s.end_fit = vm["end-fit"].as<int>();
  s.spline.order = parsed(vm, "spline-order", parse_spline_order);
  s.spline.criterion = parsed(vm, "spline-criterion", parse_spline_criterion);
  s.spline.lambda = vm["spline-lambda"].as<double>();
  // What the record's length and rate do not decide is checked here, where
  // the value is read, so that a file's section is named with it (issue 35,
  // D7); the record then bounds the cutoff and the window from above.
  require(std::isfinite(s.cutoff) && s.cutoff > 0, "cutoff", "must be a positive number (Hz)");
  require(s.savgol_window >= 3 && s.savgol_window <= 100001 && s.savgol_window % 2 == 1,
          "savgol-window", "must be odd, in 3 .. 100001 samples");
  require(s.savgol_order >= 2 && s.savgol_order < s.savgol_window, "savgol-order",
          "must be at least 2 (for accelerations) and below savgol-window");
  require(s.end_extension >= 0 && s.end_extension <= 100000, "end-extension",
          "must be in 0 .. 100000 samples");
  require(s.end_fit >= 3 && s.end_fit <= 100000, "end-fit", "must be in 3 .. 100000 samples");
  require(s.spline.criterion != SplineCriterion::fixed ||
              (s.spline.lambda > 0 && std::isfinite(s.spline.lambda)),
          "spline-lambda", "must be positive and finite with spline-criterion fixed");
  return c;
}

}  // namespace gaitlab
