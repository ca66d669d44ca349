#include "results/reproduction_files.hpp"

#include "io/numeric_csv.hpp"
#include "io/text_csv.hpp"
#include "optim/plausibility.hpp"
#include "optim/problem_presets.hpp"
#include "results/first_step_files.hpp"

namespace gaitlab {
namespace {

std::string number(double v) { return format_double(v); }

TextTable rows_table(const std::vector<ReproductionRow>& rows, const PhysicalStep& physical) {
  TextTable t;
  t.columns = {"group",
               "variant",
               "label",
               "bounds_scale",
               "max_evaluations",
               "restarts",
               "start_tf",
               "hip_bound",
               "torque_limit",
               "foot_height",
               "friction",
               "foot_scale",
               "status",
               "feasible",
               "stable",
               "violation",
               "J",
               "tf",
               "tf_minus_paper",
               "step_length",
               "hip_travel",
               "lowest_hip",
               "lowest_hip_fraction",
               "shortest_step_fraction",
               "physical"};
  for (int n : kLinkNumber) {
    t.columns.push_back("T" + std::to_string(n) + "_peak");
    t.columns.push_back("T" + std::to_string(n) + "_peak_t");
  }
  for (const char* c :
       {"straight_stance_knee_fraction", "claim_stance_exceeds_swing", "claim_T1_largest_near_tf",
        "claim_T4_smallest", "claim_straight_stance_knee", "claims_held", "active_bounds", "starts",
        "steady_tf", "steady_step_length", "largest_floquet_modulus", "evaluations", "seconds"}) {
    t.columns.push_back(c);
  }
  // Plausibility (optim/plausibility.hpp): the same items for every row.
  std::vector<Plausibility> human;
  for (const ReproductionRow& r : rows) human.push_back(r.analysis.plausibility);
  if (!human.empty()) {
    for (const PlausibilityItem& i : human.front().items) t.columns.push_back(i.key);
    t.columns.push_back("outside_human");
  }
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const ReproductionRow& r = rows[k];
    const FirstStepReport& p = r.solution.report;
    const SolveResult& best = r.solution.search.best;
    long evaluations = 0;
    double seconds = 0;
    for (const SolveResult& s : r.solution.search.runs) {
      evaluations += s.evaluations;
      seconds += s.seconds;
    }
    std::vector<std::string> row{reproduction_group_name(r.group),
                                 r.variant,
                                 r.label(),
                                 number(r.bounds_scale),
                                 std::to_string(r.max_evaluations),
                                 std::to_string(r.restarts),
                                 number(r.start_tf),
                                 number(r.hip_bound),
                                 number(r.torque_limit),
                                 number(r.foot_height),
                                 number(r.friction),
                                 number(r.foot_scale),
                                 status_name(best.status),
                                 is_feasible(best.status) ? "1" : "0",
                                 r.stable ? "1" : "0",
                                 number(best.violation),
                                 number(best.cost),
                                 number(p.duration),
                                 number(p.duration - kPaperDuration),
                                 number(p.step_length),
                                 number(p.hip_travel),
                                 number(r.lowest_hip),
                                 number(r.lowest_hip_fraction),
                                 number(r.shortest_step_fraction),
                                 is_physical_step(r, physical) ? "1" : "0"};
    for (const PeakTorque& peak : p.peak_torque) {
      row.push_back(number(peak.magnitude));
      row.push_back(number(peak.time));
    }
    const bool steady = p.steps.size() > 1;
    row.insert(
        row.end(),
        {number(p.straight_stance_knee_fraction), r.claims.stance_exceeds_swing ? "1" : "0",
         r.claims.largest_is_T1_near_touchdown ? "1" : "0", r.claims.T4_smallest ? "1" : "0",
         r.claims.straight_stance_knee ? "1" : "0", std::to_string(r.claims.held()),
         std::to_string(p.active_bounds.size()), std::to_string(r.solution.search.runs.size()),
         steady ? number(p.steps[1].duration) : "", steady ? number(p.steps[1].step_length) : "",
         r.largest_floquet ? number(*r.largest_floquet) : "", std::to_string(evaluations),
         number(seconds)});
    for (const PlausibilityItem& i : human[k].items) row.push_back(number(i.value));
    row.push_back(std::to_string(human[k].outside_count()));
    if (row.size() != t.columns.size()) {
      throw std::logic_error("reproduction.csv: a row's columns differ from the header's");
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

Json verdict_json(const ReproductionRow* r) {
  if (!r) return nullptr;
  return {{"variant", r->variant},
          {"tf", r->solution.report.duration},
          {"tf_minus_paper", r->solution.report.duration - kPaperDuration},
          {"claims_held", r->claims.held()},
          {"lowest_hip_fraction", r->lowest_hip_fraction},
          {"shortest_step_fraction", r->shortest_step_fraction}};
}

}  // namespace

Json reproduction_settings_json(const ReproductionSettings& s) {
  return {{"speed_m_s", s.speed},
          {"variants", s.variants},
          {"starts", s.starts},
          {"max_starts", s.max_starts},
          {"start_spread", s.spread},
          {"seed", s.seed},
          {"threads", s.threads},
          {"bounds_variants", s.bounds_variants},
          {"bounds_scales", s.bounds_scales},
          {"fixed_tf_variants", s.fixed_tf_variants},
          {"fixed_tf_values_s", s.fixed_tf_values},
          {"hip_bound_variants", s.hip_bound_variants},
          {"hip_bound_values", s.hip_bound_values},
          {"torque_limit_variants", s.torque_limit_variants},
          {"torque_limit_values_N_m_per_kg", s.torque_limit_values},
          {"foot_height_variants", s.foot_height_variants},
          {"foot_height_values_m", s.foot_height_values},
          {"contact_variants", s.contact_variants},
          {"friction_values", s.friction_values},
          {"foot_length_scales", s.foot_length_scales},
          {"paper_era_variants", s.paper_era_variants},
          {"paper_era_evaluations", s.paper_era_evaluations},
          {"paper_era_start_tf_s", s.paper_era_start_tf},
          {"paper_era_restarts", s.paper_era_restarts},
          {"min_hip_fraction", s.physical.min_hip_fraction},
          {"min_step_fraction", s.physical.min_step_fraction}};
}

void write_reproduction_result(const std::filesystem::path& out, ResultRecord record,
                               const FiveLinkModel& model, const ReproductionSettings& s,
                               const std::vector<ReproductionRow>& rows, double seconds) {
  record.settings = {{"reproduction", reproduction_settings_json(s)}};
  // Each variant's optimum in full, as `gaitlab optimize --problem NAME` writes it.
  MultiStartSettings starts;
  starts.starts = s.starts;
  starts.spread = s.spread;
  starts.seed = s.seed;
  starts.threads = s.threads;
  for (const ReproductionRow& r : rows) {
    if (r.group != ReproductionGroup::variant) continue;
    const FirstStepProblem problem(model, r.definition);
    ResultRecord variant = record;
    variant.command = "reproduce (variant " + r.variant + ")";
    write_first_step_result(out / "variants" / r.variant, variant, problem, r.solution, r.analysis,
                            SolverOptions{}, starts, 0.0);
  }
  write_text_csv(out / "reproduction.csv", rows_table(rows, s.physical));
  const ReproductionRow* closest = closest_to_paper(rows, ReproductionGroup::variant, std::nullopt);
  const ReproductionRow* physical = closest_to_paper(rows, ReproductionGroup::variant, s.physical);
  write_json_file(out / "reproduction.json", {{"record", record_json(record)},
                                              {"paper_tf", kPaperDuration},
                                              {"wall_time_s", seconds},
                                              {"closest_reading", verdict_json(closest)},
                                              {"closest_physical_reading", verdict_json(physical)},
                                              {"default_problem", kDefaultProblem}});
}

}  // namespace gaitlab
