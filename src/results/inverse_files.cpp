#include "results/inverse_files.hpp"

#include "io/trajectory_csv.hpp"

namespace gaitlab {

Json differentiation_settings_json(Differentiation method, const DifferentiationSettings& s) {
  Json j = {{"differentiate", differentiation_name(method)},
            {"cutoff_hz", s.cutoff},
            {"savgol_window", s.savgol_window},
            {"savgol_order", s.savgol_order},
            {"end_extension", s.end_extension},
            {"end_fit", s.end_fit}};
  if (method == Differentiation::spline) {
    j["spline_order"] = spline_order_name(s.spline.order);
    j["spline_criterion"] = spline_criterion_name(s.spline.criterion);
    if (s.spline.criterion == SplineCriterion::fixed) j["spline_lambda"] = s.spline.lambda;
  }
  return j;
}

void write_inverse_result(const std::filesystem::path& out,
                          const std::filesystem::path& record_file, ResultRecord record,
                          const FiveLinkModel& model, const Trajectory& trajectory, Json settings,
                          unsigned threads) {
  write_trajectory_csv(out, trajectory, gait_extra_columns(model, trajectory, threads), threads);
  record.settings = std::move(settings);
  write_json_file(record_file, {{"record", record_json(record)}, {"samples", trajectory.size()}});
}

}  // namespace gaitlab
