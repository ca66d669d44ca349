// gaitlab simulate: the model driven by a torque file (direct dynamics).
#include <cstdio>
#include <filesystem>

#include <numbers>
#include "cli/command.hpp"
#include "integrators/simulation.hpp"
#include "io/json_file.hpp"
#include "io/opensim_files.hpp"
#include "io/plan_file.hpp"
#include "io/result_directory.hpp"
#include "io/trajectory_csv.hpp"
#include "options/feedback_options.hpp"
#include "options/integrator_options.hpp"
#include "results/simulation_files.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  po::options_description o("gaitlab simulate: direct dynamics driven by a torque file");
  o.add_options()(
      "torques", po::value<std::string>()->required()->value_name("T.csv"),
      "torque history: columns t, T1, T2, T3, T4, T6 by name (any trajectory file), or an "
      "OpenSim .sto of <coordinate>_moment columns (docs/opensim.md)")(
      "format", po::value<std::string>()->default_value("auto"),
      "the torque file's format: auto (by extension: .sto and .mot are OpenSim's), csv, opensim")(
      "initial", po::value<std::string>()->default_value("first-row"),
      "initial state: first-row (the file's th*, thd* at its first time) or rest (upright, at "
      "rest)")("interp", po::value<std::string>()->default_value("linear"),
               "torques between samples: zoh, linear, cubic (uniform times)")(
      "rate", number_with_default(0), "Hz, output rate (0: the input's time points)")(
      "out", po::value<std::string>()->required()->value_name("OUT.csv"),
      "simulated trajectory (schema: T = applied torques, thdd = computed), then X1, X2, Y1, Ytoe")(
      "events", po::value<std::string>()->value_name("EVENTS.csv"),
      "events file (default: OUT with _events.csv); OUT with .json gets the record")(
      "plan", po::value<std::string>()->value_name("DIR"),
      "with --feedback: the plan the loop tracks (a gaitlab optimize directory)");
  o.add(integrator_options()).add(event_options()).add(model_options()).add(feedback_options());
  return o;
}

std::filesystem::path events_path(const po::variables_map& vm, const std::filesystem::path& out) {
  if (vm.count("events")) return vm["events"].as<std::string>();
  std::filesystem::path p = out;
  p.replace_extension();
  p += "_events.csv";
  return p;
}

int run(const po::variables_map& vm, const Context& context) {
  const ModelSource source = model_from(vm, context);
  const FiveLinkModel& model = source.model;
  const std::filesystem::path in = vm["torques"].as<std::string>();
  const std::filesystem::path out = vm["out"].as<std::string>();
  const std::string initial = vm["initial"].as<std::string>();
  require(initial == "first-row" || initial == "rest", "initial",
          "must be first-row or rest, not '" + initial + "'");
  const Interpolation interpolation = parsed(vm, "interp", parse_interpolation);
  std::vector<InputPath> reads{{"torques", in}};
  if (vm.count("plan")) reads.push_back({"plan", vm["plan"].as<std::string>()});
  ResultFiles files(context.reads(reads, source.inputs));  // whole, the record last
  const std::filesystem::path events = events_path(vm, out);
  const auto trajectory_file = files.add(out), events_file = files.add(events);
  const auto record_file = files.add(record_path_of(out));
  SimulationSettings settings;
  settings.integrator = integrator_settings_from(vm);
  settings.events = event_settings_from(vm);
  const double rate = vm["rate"].as<double>();
  require(rate >= 0 && std::isfinite(rate), "rate", "must be finite, not negative");
  // Upright rest needs only the torque columns; the first row's state needs
  // the whole schema.
  TorqueTable table;
  Vector5 q0 = Vector5::Constant(std::numbers::pi / 2), qd0 = Vector5::Zero();
  const InputFormat format =
      for_option("format", [&] { return input_format_of(in, vm["format"].as<std::string>()); });
  if (format == InputFormat::opensim) {
    require(initial == "rest", "initial",
            "first-row needs the state at the first time, which an OpenSim moment file does not "
            "hold: use --initial rest");
    table = read_opensim_moments(in);
  } else if (initial == "first-row") {
    const Trajectory file = read_trajectory_csv(in);
    q0 = file.front().q;
    qd0 = file.front().qd;
    for (const TrajectorySample& s : file) {
      table.t.push_back(s.t);
      table.torque.push_back(s.torque);
    }
  } else {
    table = read_torque_csv(in);
  }
  settings.output_times = table.t;
  if (rate > 0) {
    const double count = std::floor((table.t.back() - table.t.front()) * rate + 1e-9) + 1;
    require(count <= 1e7, "rate", "gives more than 10^7 output samples over the file's span");
    const int points = static_cast<int>(count);
    settings.output_times.clear();
    for (int i = 0; i < points; ++i) settings.output_times.push_back(table.t.front() + i / rate);
    if (table.t.back() - settings.output_times.back() > 1e-9 / rate) {
      settings.output_times.push_back(table.t.back());
    }
  }
  // What the table's times break (one row, a repeated time) is the file's error.
  const SampledTorques input = named_with_file(in, [&] {
    return SampledTorques(std::move(table.t), std::move(table.torque), interpolation);
  });

  const FeedbackSettings feedback = feedback_settings_from(vm);
  std::unique_ptr<PlanFile> reference;
  std::unique_ptr<FeedbackLoop> loop;
  if (feedback.active()) {
    require(vm.count("plan") > 0, "plan",
            "is needed with --feedback or --torque-limit: the plan the loop tracks");
    reference = std::make_unique<PlanFile>(read_plan_file(vm["plan"].as<std::string>()));
    loop = std::make_unique<FeedbackLoop>(model, reference->plan, input, feedback);
    settings.feedback = loop.get();
  }
  const SimulationResult result = simulate(model, input, q0, qd0, settings);
  std::vector<InputFile> inputs = source.inputs;
  inputs.push_back(input_file("torques", in));
  Json record_settings = {{"initial", initial},
                          {"interpolation", interpolation_name(interpolation)},
                          {"output_rate_hz", rate},
                          {"integrator", integrator_settings_json(settings.integrator)},
                          {"events", event_settings_json(settings.events)}};
  if (reference) {
    inputs.push_back(input_file("plan", reference->file));
    record_settings["feedback"] = feedback_settings_json(feedback);
  }
  write_simulation_result(trajectory_file, events_file, record_file, out, events.string(),
                          context.record("simulate", {}, inputs), model, result, record_settings);
  files.commit();

  std::printf("simulate: %s, %zu samples to t = %.4g s, %zu events, %ld steps, %.3g ms\n",
              simulation_status_name(result.status).c_str(), result.trajectory.size(),
              result.trajectory.back().t, result.events.size(), result.stats.steps,
              result.seconds * 1e3);
  if (!result.message.empty()) std::printf("  %s\n", result.message.c_str());
  for (const Event& e : result.events)
    std::printf("  event %s at t = %.4f s\n", event_name(e.kind).c_str(), e.t);
  std::printf("  wrote %s and %s\n", out.c_str(), events.c_str());
  return kExitOk;  // a diverging run is a result, reported above and in the files
}

}  // namespace

Command simulate_command() {
  return {"simulate", "direct dynamics: the model driven by a torque file", options, run};
}

}  // namespace gaitlab::cli
