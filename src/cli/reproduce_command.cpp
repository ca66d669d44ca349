// gaitlab reproduce: the reproduction study of docs/reproduction.md, from
// experiments/reproduction.ini.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "cli/first_step_options.hpp"
#include "experiments/reproduction.hpp"
#include "io/numeric_csv.hpp"
#include "io/text_csv.hpp"
#include "optim/problem_presets.hpp"
#include "version.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  const ReproductionSettings d;
  po::options_description o(
      "gaitlab reproduce: the paper's case under every reading of its problem "
      "(docs/reproduction.md)");
  o.add_options()("out", po::value<std::string>()->default_value("results/reproduction"),
                  "output directory: reproduction.csv, reproduction.json, variants/NAME/")(
      "speed", number_with_default(d.speed), "m/s")(
      "variants", po::value<std::string>()->default_value("spec"),
      "problem presets to solve, separated by spaces")(
      "starts", po::value<int>()->default_value(d.starts),
      "multi-start starts per solve (>= 2), doubled until the best is stable")(
      "max-starts", po::value<int>()->default_value(d.max_starts), "the doubling's limit")(
      "start-spread", number_with_default(d.spread),
      "random starts' offset, fraction of each range")(
      "seed", po::value<std::uint64_t>()->default_value(d.seed), "seed of the random starts")(
      "threads", po::value<unsigned>()->default_value(d.threads), "threads (0: all cores)")(
      "bounds-variants", po::value<std::string>()->default_value(""),
      "presets re-solved in widened boxes")(
      "bounds-scales", po::value<std::string>()->default_value("1 2 4 8"),
      "box scale factors (docs/reproduction.md, \"Search bounds\")")(
      "fixed-tf-variants", po::value<std::string>()->default_value(""),
      "presets re-solved with tf held fixed")(
      "fixed-tf-values", po::value<std::string>()->default_value("0.5 0.61 0.7 0.8 1.0 1.2"),
      "s, the fixed durations")(
      "hip-bound-variants", po::value<std::string>()->default_value(""),
      "presets re-solved with the hip's path bound at each of hip-bound-values")(
      "hip-bound-values", po::value<std::string>()->default_value("0.8 0.85 0.9 0.95"),
      "the hip's path bounds, fractions of L1 + L2")(
      "paper-era-variants", po::value<std::string>()->default_value(""),
      "presets run by a single Nelder-Mead simplex on a penalty")(
      "paper-era-evals", po::value<std::string>()->default_value("2000 5000 10000 20000 50000"),
      "evaluation budgets of those runs")("paper-era-start-tf",
                                          po::value<std::string>()->default_value("0.5 0.6 0.7"),
                                          "s, the durations those runs start from")(
      "paper-era-restarts", po::value<std::string>()->default_value("0"),
      "simplex restarts within each budget, one set of runs per value")(
      "min-hip-fraction", number_with_default(d.physical.min_hip_fraction),
      "a physical step keeps the hip above this fraction of L1 + L2")(
      "min-step-fraction", number_with_default(d.physical.min_step_fraction),
      "and lands the swing foot at least this fraction of L1 + L2 ahead");
  o.add(model_options());
  return o;
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

template <typename T>
std::vector<T> numbers(const std::string& text, const char* option) {
  std::vector<T> out;
  for (const std::string& w : words(text)) {
    std::istringstream in(w);
    T v{};
    if (!(in >> v) || !in.eof()) {
      throw std::invalid_argument(std::string("--") + option + ": '" + w + "' is not a number");
    }
    out.push_back(v);
  }
  return out;
}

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
        "steady_tf", "steady_step_length", "evaluations", "seconds"}) {
    t.columns.push_back(c);
  }
  for (const ReproductionRow& r : rows) {
    const FirstStepReport& p = r.solution.report;
    const SolveResult& best = r.solution.search.best;
    long evaluations = 0;
    double seconds = 0;
    for (const SolveResult& s : r.solution.search.runs) {
      evaluations += s.evaluations;
      seconds += s.seconds;
    }
    std::vector<std::string> row{r.group,
                                 r.variant,
                                 r.label(),
                                 number(r.bounds_scale),
                                 std::to_string(r.max_evaluations),
                                 std::to_string(r.restarts),
                                 number(r.start_tf),
                                 number(r.hip_bound),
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
         std::to_string(evaluations), number(seconds)});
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

int run(const po::variables_map& vm, const Context& context) {
  const auto began = std::chrono::steady_clock::now();
  ReproductionSettings s;
  s.speed = vm["speed"].as<double>();
  s.variants = words(vm["variants"].as<std::string>());
  s.starts = vm["starts"].as<int>();
  s.max_starts = vm["max-starts"].as<int>();
  s.spread = vm["start-spread"].as<double>();
  s.seed = vm["seed"].as<std::uint64_t>();
  s.threads = vm["threads"].as<unsigned>();
  s.bounds_variants = words(vm["bounds-variants"].as<std::string>());
  s.bounds_scales = numbers<double>(vm["bounds-scales"].as<std::string>(), "bounds-scales");
  s.fixed_tf_variants = words(vm["fixed-tf-variants"].as<std::string>());
  s.fixed_tf_values = numbers<double>(vm["fixed-tf-values"].as<std::string>(), "fixed-tf-values");
  s.hip_bound_variants = words(vm["hip-bound-variants"].as<std::string>());
  s.hip_bound_values =
      numbers<double>(vm["hip-bound-values"].as<std::string>(), "hip-bound-values");
  s.paper_era_variants = words(vm["paper-era-variants"].as<std::string>());
  s.paper_era_evaluations =
      numbers<int>(vm["paper-era-evals"].as<std::string>(), "paper-era-evals");
  s.paper_era_start_tf =
      numbers<double>(vm["paper-era-start-tf"].as<std::string>(), "paper-era-start-tf");
  s.paper_era_restarts =
      numbers<int>(vm["paper-era-restarts"].as<std::string>(), "paper-era-restarts");
  s.physical.min_hip_fraction = vm["min-hip-fraction"].as<double>();
  s.physical.min_step_fraction = vm["min-step-fraction"].as<double>();
  validate(s);
  const std::filesystem::path out = vm["out"].as<std::string>();
  const FiveLinkModel model = model_from(vm, context);

  std::printf(
      "reproduce: v = %.3g m/s, paper tf = %.2f s; %zu variants, %zu bounds runs, %zu "
      "fixed-tf runs, %zu hip-bound runs, %zu paper-era runs\n",
      s.speed, kPaperDuration, s.variants.size(), s.bounds_variants.size() * s.bounds_scales.size(),
      s.fixed_tf_variants.size() * s.fixed_tf_values.size(),
      s.hip_bound_variants.size() * s.hip_bound_values.size(),
      s.paper_era_variants.size() * s.paper_era_evaluations.size() * s.paper_era_start_tf.size() *
          s.paper_era_restarts.size());
  std::printf("  %-44s %7s %10s %6s %6s %6s  %s\n", "run", "tf s", "J", "hip/L", "claims", "stable",
              "status");
  const auto progress = [](const ReproductionRow& r) {
    std::printf("  %-44s %7.4g %10.6g %6.3f %4d/4 %6s  %s\n", r.label().c_str(),
                r.solution.report.duration, r.solution.search.best.cost, r.lowest_hip_fraction,
                r.claims.held(), r.group == "paper_era" ? "-" : (r.stable ? "yes" : "no"),
                status_name(r.solution.search.best.status).c_str());
    std::fflush(stdout);
  };
  const std::vector<ReproductionRow> rows = run_reproduction(model, s, progress);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();

  // Each variant's optimum in full, as `gaitlab optimize --problem NAME` writes it.
  MultiStartSettings starts;
  starts.starts = s.starts;
  starts.spread = s.spread;
  starts.seed = s.seed;
  starts.threads = s.threads;
  for (const ReproductionRow& r : rows) {
    if (r.group != "variant") continue;
    const FirstStepProblem problem(model, r.definition);
    write_first_step_outputs(out / "variants" / r.variant, problem, r.solution, SolverOptions{},
                             starts, 0.0,
                             {{"made_by", "gaitlab reproduce"}, {"problem", r.variant}});
  }
  write_text_csv(out / "reproduction.csv", rows_table(rows, s.physical));
  const ReproductionRow* closest = closest_to_paper(rows, "variant", std::nullopt);
  const ReproductionRow* physical = closest_to_paper(rows, "variant", s.physical);
  Json config = options_json(vm);
  if (context.config) config["config_file"] = context.config->string();
  Json record = {{"gaitlab_version", kVersion},
                 {"command", "reproduce"},
                 {"config", config},
                 {"paper_tf", kPaperDuration},
                 {"wall_time_s", seconds},
                 {"closest_reading", verdict_json(closest)},
                 {"closest_physical_reading", verdict_json(physical)},
                 {"default_problem", kDefaultProblem}};
  write_json_file(out / "reproduction.json", record);
  std::printf(
      "  closest to tf = %.2f s: %s; among physical steps (hip >= %.0f %%, step >= %.0f %% of "
      "leg): %s\n",
      kPaperDuration, closest ? closest->variant.c_str() : "none",
      100 * s.physical.min_hip_fraction, 100 * s.physical.min_step_fraction,
      physical ? physical->variant.c_str() : "none");
  std::printf("  wrote %s, %s and %s/ (%.1f s)\n", (out / "reproduction.csv").c_str(),
              (out / "reproduction.json").c_str(), (out / "variants").c_str(), seconds);
  return kExitOk;
}

}  // namespace

Command reproduce_command() {
  return {"reproduce", "the paper's case under every reading of its problem (docs/reproduction.md)",
          options, run};
}

}  // namespace gaitlab::cli
