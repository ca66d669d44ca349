#include "results/first_step_files.hpp"

#include "optim/plausibility.hpp"
#include "results/simulation_files.hpp"

#include "io/plan_file.hpp"
#include "io/trajectory_csv.hpp"

namespace gaitlab {
namespace {

Json range_json(const Range& r) { return Json::array({r.lower, r.upper}); }

Json margin_json(const PathMargin& m) { return {{"minimum", m.minimum}, {"time", m.time}}; }

Json run_json(const SolveResult& r) {
  return {{"status", status_name(r.status)},
          {"cost", r.cost},
          {"violation", r.violation},
          {"evaluations", r.evaluations},
          {"restarts", r.restarts},
          {"seconds", r.seconds},
          {"nlopt", r.message}};
}

Json peaks_json(const std::array<PeakTorque, 5>& peak) {
  Json peaks = Json::object();
  for (Eigen::Index j = 0; j < 5; ++j) {
    peaks["T" + std::to_string(kLinkNumber[j])] = {{"magnitude", peak[j].magnitude},
                                                   {"time", peak[j].time}};
  }
  return peaks;
}

// The stance foot's reaction on the fine grid (ContactReport), forces in
// body weights.
Json contact_json(const ContactReport& c, const FiveLinkModel& model) {
  const double weight = model.total_mass() * model.parameters().g;
  const auto in_weights = [&](const PathMargin& m) {
    return Json{{"minimum", m.minimum / weight}, {"time", m.time}};
  };
  return {{"least_normal_force_bw", in_weights(c.least_normal_force)},
          {"peak_normal_force_bw", in_weights(c.peak_normal_force)},
          {"rearmost_pressure_m", margin_json(c.rearmost_pressure)},
          {"foremost_pressure_m", margin_json(c.foremost_pressure)},
          {"peak_friction", margin_json(c.peak_friction)},
          {"outside_foot_fraction", c.outside_foot_fraction},
          {"of",
           "the stance foot's reaction on the fine grid: Fy, the centre of pressure forward of "
           "the ankle, |Fx|/Fy (docs/optimizer.md, \"Ground contact\"); \"minimum\" holds the "
           "extreme of each"}};
}

Json step_json(const StepReport& s, std::size_t index, const FiveLinkModel& model) {
  return {{"step", index},
          {"stance_leg", index % 2 + 1},
          {"duration", s.duration},
          {"step_length", s.step_length},
          {"hip_travel", s.hip_travel},
          {"energy", s.energy},
          {"energy_per_distance", s.energy / s.hip_travel},
          {"mean_hip_speed", s.mean_hip_speed},
          {"hip_speed_rms_error", s.hip_speed_rms_error},
          {"lowest_hip_height", margin_json(s.lowest_hip)},
          {"peak_torque", peaks_json(s.peak_torque)},
          {"margins",
           {{"stance_knee_th2_minus_th1", margin_json(s.stance_knee)},
            {"swing_knee_th3_minus_th4", margin_json(s.swing_knee)},
            {"ankle_clearance_Y1", margin_json(s.ankle_clearance)},
            {"toe_clearance", margin_json(s.toe_clearance)}}},
          {"contact", contact_json(s.contact, model)}};
}

}  // namespace

Json plausibility_json(const Plausibility& p) {
  Json items = Json::array();
  for (const PlausibilityItem& i : p.items) {
    items.push_back({{"key", i.key},
                     {"name", i.name},
                     {"value", i.value},
                     {"unit", i.unit},
                     {"time", i.time},
                     {"human", i.human},
                     {"human_is", i.at_least ? "at least" : "at most"},
                     {"outside", i.outside},
                     {"source", i.source}});
  }
  return {{"items", items},
          {"outside", p.outside_count()},
          {"active_limits", p.active_limits},
          {"of",
           "the first step on the fine grid against the gait literature's ranges "
           "(docs/optimizer.md, \"Plausibility\")"}};
}

Json model_json(const ModelParameters& p) {
  Json j = Json::object();
  for (const ParameterField& f : all_parameter_fields()) j[f.key] = p.*f.member;
  return j;
}

Json problem_json(const FirstStepDefinition& d) {
  return {{"speed", d.speed},
          {"fourier_terms", d.fourier_terms},
          {"intervals", d.intervals},
          {"constraint_refinement", d.constraint_refinement},
          {"index", performance_index_name(d.index)},
          {"power_smoothing", d.power_smoothing},
          {"touchdown", touchdown_name(d.touchdown)},
          {"hip", hip_condition_name(d.hip)},
          {"clearance", clearance_name(d.clearance)},
          {"tf", d.fixed_duration ? Json(*d.fixed_duration) : Json("free")},
          {"min_hip_travel", d.min_hip_travel},
          {"constraint_tolerance", d.constraint_tolerance},
          {"zero_initial_accelerations", d.zero_initial_accelerations},
          {"hip_height_bound", hip_height_bound_name(d.hip_height_bound)},
          {"min_hip_height", d.min_hip_height},
          {"steady_steps", d.steady_steps},
          {"steady_speed", steady_speed_name(d.steady_speed)},
          {"steady_speed_weight", d.steady_speed_weight},
          {"torque_limits", d.torque_limits
                                ? Json{{"limit_T1_T2_T3_T4_T6",
                                        std::vector<double>(d.torque_limits->limit.data(),
                                                            d.torque_limits->limit.data() + 5)},
                                       {"unit", d.torque_limits->per_kg ? "N m/kg" : "N m"}}
                                : Json(nullptr)},
          {"max_foot_height", d.max_foot_height ? Json(*d.max_foot_height) : Json(nullptr)},
          {"swing_thigh_range_rad",
           d.swing_thigh_range ? range_json(*d.swing_thigh_range) : Json(nullptr)},
          {"contact",
           d.contact ? Json{{"min_normal_force_bw", d.contact->min_normal_force}} : Json(nullptr)},
          {"bounds",
           {{"tf", range_json(d.bounds.duration)},
            {"terminal_angle", range_json(d.bounds.terminal_angle)},
            {"terminal_rate", range_json(d.bounds.terminal_rate)},
            {"acceleration", range_json(d.bounds.acceleration)},
            {"fourier", range_json(d.bounds.fourier)}}}};
}

Json solver_json(const SolverOptions& s, const MultiStartSettings& m) {
  return {{"name", algorithm_name(s.algorithm)},
          {"constraints", constraint_handling_name(s.constraints)},
          {"penalty_weight", s.penalty_weight},
          {"xtol", s.xtol},
          {"ftol_rel", s.ftol_rel},
          {"max_evaluations", s.max_evaluations},
          {"max_seconds", s.max_seconds},
          {"initial_step", s.initial_step},
          {"restarts", s.restarts},
          {"starts", m.starts},
          {"start_spread", m.spread},
          {"seed", m.seed},
          {"threads", m.threads}};
}

Json first_step_settings_json(const FirstStepDefinition& definition, const SolverOptions& solver,
                              const MultiStartSettings& starts) {
  return {{"problem", problem_json(definition)}, {"solver", solver_json(solver, starts)}};
}

Json floquet_json(const FloquetResult& f, const IntegratorSettings& integrator) {
  Json multipliers = Json::array();
  for (const std::complex<double>& m : f.multipliers) multipliers.push_back({m.real(), m.imag()});
  return {{"largest_modulus", f.largest_modulus},
          {"period_s", f.period},
          {"multipliers_re_im", multipliers},
          {"of",
           "S Phi(T, 0): one steady step's state-transition matrix, then the leg swap "
           "(docs/sensitivity.md)"},
          {"integrator", integrator_settings_json(integrator)}};
}

Json first_step_result_json(const FirstStepProblem& problem, const FirstStepSolution& solution,
                            const FirstStepAnalysis& analysis, double wall_seconds) {
  const SolveResult& best = solution.search.best;
  const FirstStepReport& r = solution.report;
  long evaluations = 0;
  Json runs = Json::array();
  for (const SolveResult& run : solution.search.runs) {
    evaluations += run.evaluations;
    runs.push_back(run_json(run));
  }
  const Json peaks = peaks_json(r.peak_torque);
  Json steps = Json::array();
  for (std::size_t i = 0; i < r.steps.size(); ++i)
    steps.push_back(step_json(r.steps[i], i, problem.model()));
  Json residuals = Json::object();
  for (const auto& [name, value] : r.terminal_residuals) residuals[name] = value;
  Json active = Json::array();
  for (const ActiveBound& b : r.active_bounds) {
    active.push_back(
        {{"variable", b.variable}, {"value", b.value}, {"bound", b.at_lower ? "lower" : "upper"}});
  }
  const NlpProblem& nlp = problem;
  Json summary = {
      {"model", model_json(problem.model().parameters())},
      {"result",
       {{"status", status_name(best.status)},
        {"feasible", is_feasible(best.status)},
        {"best_start", solution.search.best_start},
        {"cost", best.cost},
        {"violation", best.violation},
        {"evaluations", evaluations},
        {"wall_time_s", wall_seconds},
        {"nlopt", best.message}}},
      {"step",
       {{"tf", r.duration},
        {"speed", problem.definition().speed},
        {"step_length", r.step_length},
        {"hip_travel", r.hip_travel},
        {"J", r.cost},
        {"lowest_hip_height", margin_json(r.lowest_hip)},
        {"peak_torque", peaks},
        {"straight_stance_knee_fraction", r.straight_stance_knee_fraction},
        {"contact", contact_json(r.contact, problem.model())}}},
      {"constraints",
       {{"fine_points", r.fine_points},
        {"margins",
         {{"stance_knee_th2_minus_th1", margin_json(r.stance_knee)},
          {"swing_knee_th3_minus_th4", margin_json(r.swing_knee)},
          {"ankle_clearance_Y1", margin_json(r.ankle_clearance)},
          {"toe_clearance", margin_json(r.toe_clearance)}}},
        {"interpolation_bound",
         {{"knee", r.interpolation_bound_knee}, {"clearance", r.interpolation_bound_clearance}}},
        {"terminal_residuals", residuals},
        {"active_bounds", active}}},
      {"plan", plan_json(problem.motion(best.x))},
      {"decision_vector",
       {{"names", nlp.variable_names()},
        {"values", best.x},
        {"lower", nlp.lower_bounds()},
        {"upper", nlp.upper_bounds()}}},
      {"starts", runs}};
  if (solution.without_torque_limits) {
    const SolveResult& first = solution.without_torque_limits->best;
    long first_evaluations = 0;
    for (const SolveResult& run : solution.without_torque_limits->runs)
      first_evaluations += run.evaluations;
    summary["result"]["evaluations"] = evaluations + first_evaluations;
    summary["result"]["stages"] = {
        {"without_torque_limits",
         {{"status", status_name(first.status)},
          {"cost", first.cost},
          {"evaluations", first_evaluations},
          {"tf", problem.duration(first.x)}}},
        {"of",
         "the torque limits' problem is solved from the optimum without them "
         "(docs/optimizer.md, \"Physiological bounds\")"}};
  }
  summary["steps"] = std::move(steps);
  summary["plausibility"] = plausibility_json(analysis.plausibility);
  if (analysis.steady) {
    summary["periodicity_error"] = r.periodicity_error;
    summary["steady_plan"] = plan_json(*analysis.steady);
    summary["floquet"] = floquet_json(*analysis.floquet, analysis.floquet_integrator);
  }
  return summary;
}

void write_first_step_result(const std::filesystem::path& out, ResultRecord record,
                             const FirstStepProblem& problem, const FirstStepSolution& solution,
                             const FirstStepAnalysis& analysis, const SolverOptions& solver,
                             const MultiStartSettings& starts, double seconds, int samples) {
  WalkingPlan plan = walking_plan(problem, solution.search.best.x, samples);
  std::vector<ExtraColumn> extra = gait_extra_columns(problem.model(), plan.samples);
  extra.insert(extra.end(), {{"step", std::move(plan.step)},
                             {"stance_leg", std::move(plan.stance_leg)},
                             {"stance_x", std::move(plan.stance_x)}});
  write_trajectory_csv(out / "trajectory.csv", plan.samples, extra);
  record.settings = first_step_settings_json(problem.definition(), solver, starts);
  record.settings["samples"] = samples;
  Json summary = {{"record", record_json(record)}};
  summary.update(first_step_result_json(problem, solution, analysis, seconds));
  write_json_file(out / "summary.json", summary);
}

}  // namespace gaitlab
