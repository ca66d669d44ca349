// gaitlab export-opensim: a plan (or any trajectory file) and its model in
// OpenSim's files (docs/opensim.md).
#include <cstdio>
#include <filesystem>

#include "cli/command.hpp"
#include "io/plan_file.hpp"
#include "io/result_directory.hpp"
#include "io/trajectory_csv.hpp"
#include "results/opensim_export.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  po::options_description o(
      "gaitlab export-opensim: model.osim, motion.mot, inverse_dynamics.sto and the ground "
      "reaction as external loads (external_loads.xml and .mot) of a plan or a "
      "trajectory file");
  o.add_options()(
      "plan", po::value<std::string>()->value_name("DIR"),
      "output directory of gaitlab optimize (its summary.json: the plan and its model)")(
      "trajectory", po::value<std::string>()->value_name("FILE.csv"),
      "instead of --plan: a trajectory file of the spec's schema (with T1..T6), on the model of "
      "--params")(
      "out", po::value<std::string>()->required()->value_name("DIR"),
      "output directory: model.osim, motion.mot, inverse_dynamics.sto, external_loads.xml, "
      "external_loads.mot, export.json")("samples", po::value<int>()->default_value(201),
                                         "rows of the motion (with --plan)");
  o.add(model_options());
  return o;
}

int run(const po::variables_map& vm, const Context& context) {
  const bool from_plan = vm.count("plan") > 0;
  if (from_plan == (vm.count("trajectory") > 0)) {
    throw OptionError("plan",
                      "export-opensim: give exactly one of --plan DIR and --trajectory FILE");
  }
  const std::filesystem::path out = vm["out"].as<std::string>();
  std::vector<InputPath> reads;
  if (from_plan) reads.push_back({"plan", vm["plan"].as<std::string>()});
  if (!from_plan) reads.push_back({"trajectory", vm["trajectory"].as<std::string>()});
  if (vm.count("params")) reads.push_back({"params", vm["params"].as<std::string>()});
  ResultDirectory set(out, context.reads(reads));
  std::optional<FiveLinkModel> model;
  Trajectory trajectory;
  std::vector<InputFile> inputs;
  if (from_plan) {
    if (vm.count("params")) {
      throw OptionError("params", "--params: a plan carries its own model; leave --params out");
    }
    const int samples = vm["samples"].as<int>();
    require(samples >= 2 && samples <= 1'000'000, "samples", "must be in 2..1000000");
    const PlanFile plan = read_plan_file(vm["plan"].as<std::string>());
    model.emplace(plan.model);
    trajectory = with_inverse_dynamics_torques(*model, plan.plan.sample(samples));
    inputs.push_back(input_file("plan", plan.file));
  } else {
    const ModelSource source = model_from(vm, context);
    model.emplace(source.model);
    inputs = source.inputs;
    const std::string file = vm["trajectory"].as<std::string>();
    trajectory = read_trajectory_csv(file);
    inputs.push_back(input_file("trajectory", file));
  }
  write_opensim_export(set.path(), context.record("export-opensim", {}, inputs), *model,
                       trajectory);
  set.commit();
  std::printf("export-opensim: %zu samples, t = %g .. %g s\n", trajectory.size(),
              trajectory.front().t, trajectory.back().t);
  std::printf(
      "  wrote %s/{model.osim, motion.mot, inverse_dynamics.sto, external_loads.xml, "
      "external_loads.mot, export.json}\n",
      out.c_str());
  return kExitOk;
}

}  // namespace

Command export_opensim_command() {
  return {"export-opensim", "a plan or trajectory and its model as OpenSim .osim, .mot and .sto",
          options, run};
}

}  // namespace gaitlab::cli
