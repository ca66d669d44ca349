#include "cli/study_inputs.hpp"

#include "results/study_directory.hpp"

namespace gaitlab::cli {

po::options_description study_file_options(const std::string& caption, const std::string& file_help,
                                           const std::string& trials_help) {
  po::options_description o(caption);
  o.add_options()("file", po::value<std::string>()->required()->value_name("FILE"),
                  file_help.c_str())("out", po::value<std::string>(),
                                     "output directory (default: results/ and the file's stem)")(
      "plan", po::value<std::string>()->value_name("DIR"),
      "the plan's directory (overrides the file's plan or speed)")(
      "trials", po::value<int>(), trials_help.c_str())("threads", threads_with_default(0),
                                                       "threads (0: all cores)");
  return o;
}

StudyRun study_run_from(const po::variables_map& vm) {
  StudyRun r;
  r.file = vm["file"].as<std::string>();
  r.out = vm.count("out") ? std::filesystem::path(vm["out"].as<std::string>())
                          : std::filesystem::path("results") / r.file.stem();
  if (vm.count("trials")) {
    r.overrides.trials = vm["trials"].as<int>();
    require(*r.overrides.trials >= 1, "trials", "must be at least 1");
  }
  if (vm.count("plan")) r.overrides.plan = vm["plan"].as<std::string>();
  return r;
}

PlanFile resolve_study_plan(const PlanSource& source, const ResultDirectory& set,
                            ResultRecord& record) {
  PlanFile plan = source.directory ? read_plan_file(*source.directory)
                                   : write_study_plan(set.path(), record,
                                                      solve_study_plan(source.speed.value()));
  InputFile input = input_file("plan", plan.file);
  if (!source.directory) input.path = set.final_path_of(plan.file).string();
  record.inputs.push_back(input);
  return plan;
}

}  // namespace gaitlab::cli
