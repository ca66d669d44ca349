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
                          const std::filesystem::path& record_file,
                          const std::filesystem::path& out_name, ResultRecord record,
                          const FiveLinkModel& model, const Trajectory& trajectory, Json settings,
                          unsigned threads) {
  ContentHash hash;  // of the bytes as they are written, for the record
  write_trajectory_csv(out, trajectory, gait_extra_columns(model, trajectory, threads), threads,
                       &hash);
  record.settings = std::move(settings);
  record.outputs = {output_file(hash, out_name)};
  write_json_file(record_file, {{"record", record_json(record)}, {"samples", trajectory.size()}});
}

}  // namespace gaitlab
