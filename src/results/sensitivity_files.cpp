#include "results/sensitivity_files.hpp"

#include "io/json_file.hpp"
#include "io/numeric_csv.hpp"
#include "io/text_csv.hpp"
#include "model/units.hpp"
#include "results/first_step_files.hpp"
#include "results/simulation_files.hpp"

namespace gaitlab {
namespace {

std::string joint_name(Eigen::Index j) { return "th" + std::to_string(kLinkNumber[j]); }

Json effect_json(const ParameterEffect& e) {
  std::vector<double> per_joint(e.deg_per_percent.data(), e.deg_per_percent.data() + 5);
  return {{"parameter", e.parameter},
          {"at", e.at},
          {"t", e.t},
          {"largest_deg_per_percent", e.largest},
          {"joint", joint_name(e.joint)},
          {"deg_per_percent", per_joint}};
}

}  // namespace

void write_prediction_csv(const std::filesystem::path& path,
                          const std::vector<ArmPrediction>& predictions) {
  TextTable t{{"arm", "level", "t", "median_deg", "p05_deg", "p95_deg"}, {}};
  for (const ArmPrediction& a : predictions) {
    for (const DeviationPrediction& p : a.levels) {
      for (std::size_t i = 0; i < p.t.size(); ++i) {
        t.rows.push_back({a.arm, format_double(p.level), format_double(p.t[i]),
                          format_double(p.median[i]), format_double(p.p05[i]),
                          format_double(p.p95[i])});
      }
    }
  }
  write_text_csv(path, t);
}

void write_sensitivity_result(const std::filesystem::path& out, ResultRecord record,
                              const SensitivityReport& r, const ReplaySettings& replay,
                              const LinearSettings& linear,
                              const std::vector<ArmPrediction>& predictions) {
  NumericTable sv;
  sv.columns = {"t"};
  for (int k = 1; k <= 10; ++k) sv.columns.push_back("sigma" + std::to_string(k));
  sv.columns.push_back("ftle_per_s");
  for (std::size_t i = 0; i < r.run.t.size(); ++i) {
    std::vector<double> row{r.run.t[i]};
    row.insert(row.end(), r.singular_values[i].begin(), r.singular_values[i].end());
    row.push_back(r.ftle[i]);
    sv.add_row(row);
  }
  write_numeric_csv(out / "singular_values.csv", sv);

  TextTable pt{{"rank", "parameter", "unit", "at", "t"}, {}};
  for (Eigen::Index j = 0; j < 5; ++j)
    pt.columns.push_back("d" + joint_name(j) + "_deg_per_percent");
  pt.columns.insert(pt.columns.end(), {"largest_deg_per_percent", "joint"});
  std::string at;
  int rank = 0;
  for (const ParameterEffect& e : r.effects) {
    rank = e.at == at ? rank + 1 : 1;
    at = e.at;
    std::string unit = "1 % of the parameter";
    for (const SensitivityParameter& p : r.run.parameters) {
      if (p.name != e.parameter) continue;
      if (p.kind == SensitivityParameter::Kind::torque_bias) unit = "1 % of the joint's RMS torque";
      if (p.kind == SensitivityParameter::Kind::torque_gain) unit = "1 % of the joint's torque";
    }
    std::vector<std::string> row{std::to_string(rank), e.parameter, unit, e.at, format_double(e.t)};
    for (Eigen::Index j = 0; j < 5; ++j) row.push_back(format_double(e.deg_per_percent[j]));
    row.insert(row.end(), {format_double(e.largest), joint_name(e.joint)});
    pt.rows.push_back(std::move(row));
  }
  write_text_csv(out / "parameters.csv", pt);
  if (!predictions.empty()) write_prediction_csv(out / "prediction.csv", predictions);

  const std::size_t last = r.run.t.size() - 1;
  Json direction = Json::object();
  for (Eigen::Index j = 0; j < 5; ++j) {
    direction["d" + joint_name(j)] = r.amplified_direction[j];
    direction["d" + joint_name(j).replace(0, 2, "thd")] = r.amplified_direction[5 + j];
  }
  Json leading = Json::array();
  for (std::size_t k = 0; k < r.effects.size() && k < 3; ++k)
    leading.push_back(effect_json(r.effects[k]));
  Json arms = Json::array();
  for (const ArmPrediction& a : predictions) {
    Json levels = Json::array();
    for (const DeviationPrediction& p : a.levels) {
      levels.push_back({{"level", p.level},
                        {"rate_exceeds_1deg", p.rate_exceeds_1deg},
                        {"median_time_to_1deg_s",
                         p.median_time_to_1deg ? Json(*p.median_time_to_1deg) : Json(nullptr)}});
    }
    Json components = Json::object();
    for (int c = 0; c < kLinearComponents; ++c) {
      components[linear_component_name(static_cast<LinearComponent>(c))] =
          a.response.component_rms.back()[static_cast<std::size_t>(c)] * kDegPerRad;
    }
    arms.push_back({{"arm", a.arm},
                    {"levels", levels},
                    {"rms_deg_at_level_1_at_end", components},
                    {"seconds", a.response.seconds}});
  }
  record.settings = {{"replay", replay_settings_json(replay)},
                     {"linear",
                      {{"integrator", integrator_settings_json(linear.integrator)},
                       {"substeps", linear.substeps},
                       {"draws", linear.draws},
                       {"seed", linear.seed}}}};
  const Json result = {
      {"record", record_json(record)},
      {"end_s", r.run.t[last]},
      {"replay_status", simulation_status_name(r.replay.simulation.status)},
      {"amplification",
       {{"sigma1_at_end", r.singular_values[last][0]},
        {"sigma10_at_end", r.singular_values[last][9]},
        {"ftle_at_end_per_s", r.ftle[last]},
        {"state_units", "angles in deg, rates in deg/s (Phi is the same in rad, rad/s)"},
        {"most_amplified_initial_direction", direction}}},
      {"leading_parameters_at_end", leading},
      {"predictions", arms},
      {"run",
       {{"sensitivities", 10 + r.run.parameters.size()},
        {"steps", r.run.stats.steps},
        {"sensitivity_seconds", r.run.seconds}}}};
  write_json_file(out / "sensitivity.json", result);
}

}  // namespace gaitlab
