#include "results/simulation_files.hpp"

#include "io/atomic_file.hpp"
#include "io/numeric_csv.hpp"
#include "io/trajectory_csv.hpp"
#include "model/units.hpp"

namespace gaitlab {
namespace {

constexpr double kDeg = kDegPerRad;

Json event_json(const Event& e) {
  return {{"event", event_name(e.kind)},
          {"t", e.t},
          {"q", std::vector<double>(e.q.begin(), e.q.end())},
          {"qd", std::vector<double>(e.qd.begin(), e.qd.end())}};
}

}  // namespace

void write_events_csv(const std::filesystem::path& path, const std::vector<Event>& events) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "event,t";
    for (const char* prefix : {"th", "thd"}) {
      for (int n : kLinkNumber) out << ',' << prefix << n;
    }
    out << '\n';
    for (const Event& e : events) {
      out << event_name(e.kind) << ',' << format_double(e.t);
      for (double v : e.q) out << ',' << format_double(v);
      for (double v : e.qd) out << ',' << format_double(v);
      out << '\n';
    }
  });
}

void write_deviation_csv(const std::filesystem::path& path, const ReplayDeviation& d) {
  NumericTable table;
  table.columns = {"t"};
  for (int n : kLinkNumber) table.columns.push_back("dth" + std::to_string(n));
  table.columns.insert(table.columns.end(),
                       {"hip_dx", "hip_dy", "ankle_dx", "ankle_dy", "max_dth"});
  for (std::size_t i = 0; i < d.t.size(); ++i) {
    std::vector<double> row{d.t[i]};
    for (double v : d.angle[i]) row.push_back(v * kDeg);
    row.insert(row.end(), {d.hip[i].x(), d.hip[i].y(), d.swing_ankle[i].x(), d.swing_ankle[i].y(),
                           d.angle[i].cwiseAbs().maxCoeff() * kDeg});
    table.add_row(row);
  }
  write_numeric_csv(path, table);
}

Json integrator_settings_json(const IntegratorSettings& s) {
  Json j = {{"method", ode_method_name(s.method)}};
  if (s.method == OdeMethod::erk) {
    j["table"] = erk_table_name(s.table);
  } else {
    j["iteration"] = nonlinear_iteration_name(s.iteration);
    j["jacobian"] = jacobian_source_name(s.jacobian);
  }
  j.update(
      {{"rtol", s.rtol}, {"atol", s.atol}, {"max_steps", s.max_steps}, {"max_step_s", s.max_step}});
  return j;
}

Json event_settings_json(const EventSettings& s) {
  Json stop = Json::array();
  for (EventKind k : s.stop_on) stop.push_back(event_name(k));
  return {{"scuff_depth_m", s.scuff_depth},
          {"toe", s.toe},
          {"hyperextension_deg", s.hyperextension * kDeg},
          {"trunk_tilt_deg", s.trunk_tilt * kDeg},
          {"fall_height_m", s.fall_height},
          {"contact", s.contact},
          {"pressure_margin_m", s.pressure_margin},
          {"friction_margin", s.friction_margin},
          {"lift_off_force_bw", s.lift_off_force},
          {"early_touchdown_window", s.early_touchdown_window},
          {"stop_on", stop}};
}

Json simulation_json(const SimulationResult& r) {
  Json events = Json::array();
  for (const Event& e : r.events) events.push_back(event_json(e));
  return {{"status", simulation_status_name(r.status)},
          {"message", r.message},
          {"end_time", r.trajectory.empty() ? 0.0 : r.trajectory.back().t},
          {"wall_time_s", r.seconds},
          {"stats",
           {{"steps", r.stats.steps},
            {"rhs_evaluations", r.stats.rhs_evaluations},
            {"jacobian_evaluations", r.stats.jacobian_evaluations},
            {"error_test_failures", r.stats.error_test_failures},
            {"nonlinear_failures", r.stats.nonlinear_failures},
            {"root_evaluations", r.stats.root_evaluations}}},
          {"events", events}};
}

Json numerical_floor_json(const NumericalFloor& f, const IntegratorSettings& s) {
  const IntegratorSettings tight = tightened(s, f.factor);
  return {{"factor", f.factor},
          {"at_settings",
           {{"rtol", s.rtol},
            {"atol", s.atol},
            {"final_deg", f.final_deviation * kDeg},
            {"max_deg", f.max_deviation * kDeg}}},
          {"tightened",
           {{"rtol", tight.rtol},
            {"atol", tight.atol},
            {"final_deg", f.tight_final_deviation * kDeg},
            {"max_deg", f.tight_max_deviation * kDeg}}}};
}

Json feedback_settings_json(const FeedbackSettings& f) {
  return {{"law", feedback_law_name(f.law)},
          {"omega_rad_per_s", f.omega},
          {"zeta", f.zeta},
          {"delay_s", f.delay},
          {"sensor_angle_noise_deg", f.angle_noise * kDeg},
          {"sensor_rate_noise_deg_per_s", f.rate_noise * kDeg},
          {"sensor_rate_hz", f.sensor_rate},
          {"sensor_seed", f.seed},
          {"torque_limit_Nm", f.torque_limit},
          {"controller_model", f.controller_knows_simulated_model ? "simulated" : "plan"},
          {"pd_mass", f.pd_diagonal ? "diagonal" : "full"},
          {"tolerance_factor", f.tolerance_factor},
          {"kp_Nm_per_rad",
           f.kp ? Json(std::vector<double>(f.kp->begin(), f.kp->end())) : Json(nullptr)},
          {"kd_Nm_s_per_rad",
           f.kd ? Json(std::vector<double>(f.kd->begin(), f.kd->end())) : Json(nullptr)}};
}

Json feedback_summary_json(const FeedbackSummary& f) {
  return {{"torque_share", f.torque_share},
          {"peak_feedback_Nm", f.peak_feedback},
          {"saturated_share", f.saturated_share},
          {"saturated", f.saturated()}};
}

Json replay_settings_json(const ReplaySettings& s) {
  Json j = {{"input",
             {{"kind", replay_input_name(s.input)},
              {"sample_rate_hz", s.sample_rate},
              {"interpolation", interpolation_name(s.interpolation)}}},
            {"output_points", s.output_points},
            {"integrator", integrator_settings_json(s.integrator)},
            {"events", event_settings_json(s.events)}};
  // Open-loop records stay as they were.
  if (s.feedback.active()) j["feedback"] = feedback_settings_json(s.feedback);
  return j;
}

Json replay_json(const ReplayResult& r) {
  Json exceeds = Json::object();
  for (std::size_t k = 0; k < kDeviationThresholdsDeg.size(); ++k) {
    exceeds[format_double(kDeviationThresholdsDeg[k]) + "_deg"] =
        r.first_exceeds[k] ? Json(*r.first_exceeds[k]) : Json(nullptr);
  }
  const ReplayDeviation& d = r.deviation;
  Json final_deviation = Json::object();
  if (!d.t.empty()) {
    const Vector5 degrees = d.angle.back() * kDeg;
    final_deviation = {{"t", d.t.back()},
                       {"angle_deg", std::vector<double>(degrees.begin(), degrees.end())},
                       {"hip_m", {d.hip.back().x(), d.hip.back().y()}},
                       {"swing_ankle_m", {d.swing_ankle.back().x(), d.swing_ankle.back().y()}}};
  }
  Json j = {{"simulation", simulation_json(r.simulation)},
            {"deviation",
             {{"first_exceeds_s", exceeds},
              {"max_angle_deg", r.max_angle_deviation * kDeg},
              {"final_angle_deg", r.final_angle_deviation * kDeg},
              {"final", final_deviation}}}};
  if (r.feedback) j["feedback"] = feedback_summary_json(*r.feedback);
  return j;
}

void write_replay_result(const std::filesystem::path& out, ResultRecord record,
                         const FiveLinkModel& model, const ReplayResult& r,
                         const ReplaySettings& settings, double plan_tf,
                         const NumericalFloor& floor, double integration_error) {
  write_trajectory_csv(out / "replay.csv", r.simulation.trajectory,
                       gait_extra_columns(model, r.simulation.trajectory));
  write_deviation_csv(out / "deviation.csv", r.deviation);
  write_events_csv(out / "events.csv", r.simulation.events);
  record.settings = {{"replay", replay_settings_json(settings)}};
  Json summary = {{"record", record_json(record)}, {"plan_tf", plan_tf}};
  summary.update(replay_json(r));
  summary["numerical_floor"] = numerical_floor_json(floor, settings.integrator);
  summary["numerical_floor"]["this_run_vs_tightened_deg"] = degrees(integration_error);
  write_json_file(out / "replay.json", summary);
}

void write_simulation_result(const std::filesystem::path& out, const std::filesystem::path& events,
                             const std::filesystem::path& record_file,
                             const std::filesystem::path& out_name, const std::string& events_name,
                             ResultRecord record, const FiveLinkModel& model,
                             const SimulationResult& result, Json settings) {
  ContentHash hash;  // of the bytes as they are written, for the record
  write_trajectory_csv(out, result.trajectory, gait_extra_columns(model, result.trajectory), 1,
                       &hash);
  write_events_csv(events, result.events);
  record.settings = std::move(settings);
  record.outputs = {output_file(hash, out_name), output_file(events, events_name)};
  write_json_file(record_file, {{"record", record_json(record)},
                                {"events_file", events_name},
                                {"simulation", simulation_json(result)}});
}

}  // namespace gaitlab
