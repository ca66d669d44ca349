#include "results/gain_scan_files.hpp"

#include "io/json_file.hpp"
#include "io/text_csv.hpp"
#include "results/simulation_files.hpp"
#include "results/study_json.hpp"
#include "util/format_double.hpp"

namespace gaitlab {
namespace {

std::string cell(const std::optional<double>& v) { return v ? format_double(*v) : ""; }
Json value(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

}  // namespace

void write_gain_scan_result(const std::filesystem::path& out, ResultRecord record,
                            const StudyDefinition& study, const GainScanSettings& scan,
                            const GainScanResult& result) {
  TextTable points{
      {"arm", "level", "delay_s", "omega_rad_per_s", "trials", "violations", "rate", "rate_low",
       "rate_high", "median_feedback_share", "median_max_deviation_deg", "bisection"},
      {}};
  for (const GainScanPoint& p : result.points) {
    points.rows.push_back(
        {p.arm, format_double(p.level), format_double(p.delay), format_double(p.omega),
         std::to_string(p.trials), std::to_string(p.violations), format_double(p.rate),
         format_double(p.rate_low), format_double(p.rate_high), format_double(p.median_share),
         format_double(p.median_max_deviation), p.bisection ? "1" : "0"});
  }
  write_text_csv(out / "scan.csv", points);

  TextTable windows{{"arm", "level", "delay_s", "least_omega", "least_bracket", "greatest_omega",
                     "greatest_bracket", "uncertain_low", "uncertain_high", "share_at_least",
                     "floor_omega", "floor_deg"},
                    {}};
  Json window_json = Json::array();
  for (const GainWindow& w : result.windows) {
    // trial 0 at floor_omega against 1/100 of its tolerances
    Json floor = trial_floor_json(w.floor);
    floor["omega_rad_per_s"] = w.floor_omega;
    windows.rows.push_back({w.arm, format_double(w.level), format_double(w.delay),
                            cell(w.least_omega), cell(w.least_bracket), cell(w.greatest_omega),
                            cell(w.greatest_bracket), cell(w.uncertain_low), cell(w.uncertain_high),
                            cell(w.share_at_least), format_double(w.floor_omega),
                            format_double(w.floor.floor_deg)});
    window_json.push_back({{"arm", w.arm},
                           {"level", w.level},
                           {"delay_s", w.delay},
                           {"least_omega", value(w.least_omega)},
                           {"least_bracket", value(w.least_bracket)},
                           {"greatest_omega", value(w.greatest_omega)},
                           {"greatest_bracket", value(w.greatest_bracket)},
                           {"uncertain_low", value(w.uncertain_low)},
                           {"uncertain_high", value(w.uncertain_high)},
                           {"share_at_least", value(w.share_at_least)},
                           {"floor", floor}});
  }
  write_text_csv(out / "window.csv", windows);

  Json f = feedback_settings_json(scan.feedback);
  f.erase("omega_rad_per_s");
  f.erase("delay_s");
  f.erase("sensor_seed");  // drawn per trial
  record.settings = {
      {"study", study_json(study)},
      {"scan",
       {{"feedback", f},
        {"omegas_rad_per_s", scan.omegas},
        {"delays_s", scan.delays},
        {"target_rate", scan.target_rate},
        {"bisection_steps", scan.bisection_steps},
        {"criterion", scan_criterion_name(scan.criterion)},
        {"failure", scan.criterion == ScanCriterion::any_violation
                        ? "any constraint event, an integrator failure or a diverged run"
                        : "a fall, an integrator failure or a diverged run"}}}};
  write_json_file(out / "scan.json", {{"record", record_json(record)},
                                      {"windows", window_json},
                                      {"run",
                                       {{"points", result.points.size()},
                                        {"trials", result.trials_run},
                                        {"seconds", result.seconds}}}});
}

}  // namespace gaitlab
