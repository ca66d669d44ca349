#include "results/study_json.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "results/inverse_files.hpp"
#include "results/simulation_files.hpp"
#include "util/format_double.hpp"

namespace gaitlab {

Json trial_floor_json(const StudyContext::TrialFloor& floor) {
  return {{"trial", 0},
          {"rtol", floor.rtol},
          {"atol", floor.atol},
          {"steps", floor.steps},
          {"tight_steps", floor.tight_steps},
          {"floor_deg", floor.floor_deg}};
}

Json study_floors_json(const StudyFloors& f, const StudyDefinition& study) {
  Json floors = Json::object();
  Json unperturbed = Json::object();
  for (std::size_t a = 0; a < study.arms.size(); ++a) {
    const TrialRecord& r = f.unperturbed.at(a);
    Json j = {{"side", study_side_name(r.side)}};
    if (r.side == StudySide::direct) {
      j.update({{"status", r.status},
                {"end_t", r.end_time.value_or(0)},
                {"max_deviation_deg", r.max_deviation.value_or(0)},
                {"final_deviation_deg", r.final_deviation.value_or(0)}});
    } else {
      std::vector<double> rms, own;
      for (std::size_t k = 0; k < 5; ++k) {
        rms.push_back(r.rms_error[k].value_or(0));
        own.push_back(r.own_relative_rms_error[k].value_or(0));
      }
      j.update({{"rms_error_Nm", rms},
                {"own_relative_rms_error", own},
                {"relative_rms_error", r.relative_rms_error.value_or(0)},
                {"interior_relative_rms_error", r.interior_relative_rms_error.value_or(0)},
                {"worst_joint_relative_rms_error", r.worst_joint_relative_rms_error.value_or(0)}});
    }
    unperturbed[study.arms[a].name] = j;
  }
  if (f.integration) {
    floors["integration"] = numerical_floor_json(*f.integration, study.replay.integrator);
  }
  floors["unperturbed"] = unperturbed;
  if (f.trials) {
    Json trials = Json::object();
    for (const auto& [arm, floor] : f.trials->arms) {
      Json j = trial_floor_json(floor);
      j["level"] = f.trials->level;
      trials[arm] = j;
    }
    floors["trials"] = trials;
  }
  return floors;
}

Json study_json(const StudyDefinition& s) {
  Json arms = Json::array();
  for (const StudyArm& a : s.arms) {
    Json arm = {{"name", a.name}, {"side", study_side_name(a.side)}};
    if (a.side == StudySide::direct) {
      const DirectPerturbation& d = a.direct;
      arm["torque_noise"] = d.torque_noise;
      arm["torque_cutoff_hz"] = d.torque_cutoff;
      arm["torque_bias"] = d.torque_bias;
      arm["torque_gain"] = d.torque_gain;
      arm["torque_units"] = d.torque_absolute ? "absolute" : "relative";
      arm["model_error"] = d.model_error;
      arm["model_distribution"] = d.model_uniform ? "uniform" : "gaussian";
      arm["initial_angle"] = d.initial_angle;
      arm["initial_rate"] = d.initial_rate;
      if (d.feedback.active()) {
        Json f = feedback_settings_json(d.feedback);
        f.erase("sensor_seed");  // drawn per trial
        arm["feedback"] = f;
      }
    } else {
      const InversePerturbation& i = a.inverse;
      arm["angle_noise"] = i.angle_noise;
      arm["angle_units"] = i.angle_degrees ? "degrees" : "relative";
      arm.update(differentiation_settings_json(i.method, i.settings));
    }
    arms.push_back(arm);
  }
  Json j = {{"name", s.name},
            {"levels", s.levels},
            {"trials", s.trials},
            {"seed", s.seed},
            {"fs", s.sample_rate},
            {"record_margins_s", {{"before", s.margins.before}, {"after", s.margins.after}}},
            {"torque_input", replay_input_name(s.replay.input)},
            {"interpolation", interpolation_name(s.replay.interpolation)},
            {"output_points", s.replay.output_points},
            {"integrator", integrator_settings_json(s.replay.integrator)},
            {"events", event_settings_json(s.replay.events)},
            {"arms", arms}};
  if (s.linear) {
    j["linear"] = {{"integrator", integrator_settings_json(s.linear_settings.integrator)},
                   {"substeps", s.linear_settings.substeps},
                   {"draws", s.linear_settings.draws},
                   {"seed", s.linear_settings.seed}};
  }
  return j;
}

StudyDefinition study_definition_from_json(const Json& study) {
  StudyDefinition s;
  s.levels = study.at("levels").get<std::vector<double>>();
  s.trials = study.at("trials").get<int>();
  for (const Json& arm : study.at("arms")) {
    StudyArm a;
    a.name = arm.at("name").get<std::string>();
    a.side = parse_study_side(arm.at("side").get<std::string>());
    s.arms.push_back(a);
  }
  return s;
}

namespace {

std::vector<double> values(const Vector5& v) { return {v.begin(), v.end()}; }

Json measured_record_json(const MeasuredRecord& r) {
  return {{"samples", r.t.size()},
          {"step_samples", r.step_end - r.step_begin},
          {"before", r.before_source},
          {"after", r.after_source},
          {"interior", "the step's samples with " + format_double(kInteriorFraction) +
                           " tf <= t <= " + format_double(1 - kInteriorFraction) + " tf"}};
}

}  // namespace

Json study_result_json(ResultRecord record, const StudyContext& context, const RunSettings& run,
                       const StudyOutcome& outcome) {
  const StudyDefinition& study = context.study();
  record.settings = {
      {"study", study_json(study)},
      {"run",
       {{"threads", run.threads},
        {"shard", std::to_string(run.shard.index) + "/" + std::to_string(run.shard.count)}}}};
  return {{"record", record_json(record)},
          {"plan_tf", context.plan().duration()},
          {"scales",
           {{"torque_rms_Nm", values(context.torque_rms())},
            {"angle_rms_rad", context.angle_rms()},
            {"plan_peak_torque_Nm", context.plan_peak_torque()},
            {"plan_joint_peak_torque_Nm", values(context.plan_joint_peak_torque())}}},
          {"measured_record", measured_record_json(context.record())},
          {"floors", study_floors_json(outcome.floors, study)},
          {"run",
           {{"trials", outcome.trials},
            {"wall_time_s", outcome.seconds},
            {"trials_per_second", outcome.trials / std::max(outcome.seconds, 1e-9)}}}};
}

}  // namespace gaitlab
