// gaitlab reproduce: the reproduction study of docs/reproduction.md, from
// experiments/reproduction.ini.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "cli/command.hpp"
#include "io/result_directory.hpp"
#include "options/reproduction_options.hpp"
#include "results/reproduction_files.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  po::options_description o("gaitlab reproduce");
  o.add_options()("out", po::value<std::string>()->default_value("results/reproduction"),
                  "output directory: reproduction.csv, reproduction.json, variants/NAME/");
  o.add(reproduction_options()).add(model_options());
  return o;
}

int run(const po::variables_map& vm, const Context& context) {
  const auto began = std::chrono::steady_clock::now();
  const ReproductionSettings s = reproduction_settings_from(vm);
  const std::filesystem::path out = vm["out"].as<std::string>();
  const ModelSource model = model_from(vm, context);
  ResultDirectory set(out, context.reads({}, model.inputs));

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
                r.claims.held(),
                r.group == ReproductionGroup::paper_era ? "-" : (r.stable ? "yes" : "no"),
                status_name(r.solution.search.best.status).c_str());
    std::fflush(stdout);
  };
  const std::vector<ReproductionRow> rows = run_reproduction(model.model, s, progress);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();

  write_reproduction_result(set.path(), context.record("reproduce", s.seed, model.inputs),
                            model.model, s, rows, seconds);
  set.commit();
  const ReproductionRow* closest = closest_to_paper(rows, ReproductionGroup::variant, std::nullopt);
  const ReproductionRow* physical = closest_to_paper(rows, ReproductionGroup::variant, s.physical);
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
