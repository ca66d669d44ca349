// gaitlab merge: the parts of a sharded study back into one.
#include <cstdio>
#include <filesystem>

#include "cli/command.hpp"
#include "experiments/study_files.hpp"
#include "io/json_file.hpp"
#include "version.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  po::options_description o("gaitlab merge DIR...: combine the shards of one study");
  o.add_options()("parts", po::value<std::vector<std::string>>()->required()->value_name("DIR"),
                  "output directories of gaitlab study --shard I/N")(
      "out", po::value<std::string>()->required()->value_name("DIR"), "merged output directory");
  return o;
}

// The study definition back from study.json (levels, trials and the arms'
// names are what sorting and summarizing need).
StudyDefinition definition_from(const Json& study) {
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

int run(const po::variables_map& vm, const Context&) {
  const std::vector<std::string> parts = vm["parts"].as<std::vector<std::string>>();
  const std::filesystem::path out = vm["out"].as<std::string>();
  Json first;
  std::vector<TrialRecord> records;
  Json shards = Json::array();
  double seconds = 0;
  for (const std::string& part : parts) {
    const Json record = read_json_file(std::filesystem::path(part) / "study.json");
    if (first.is_null()) {
      first = record;
    } else if (record.at("study") != first.at("study") || record.at("plan") != first.at("plan")) {
      throw std::runtime_error(part + ": a different study (or plan) from " + parts.front());
    }
    shards.push_back(record.at("run").at("shard"));
    seconds += record.at("run").at("wall_time_s").get<double>();
    std::vector<TrialRecord> mine = read_trials_csv(std::filesystem::path(part) / "trials.csv");
    read_deviation_curves_csv(std::filesystem::path(part) / "deviation_curves.csv", mine);
    records.insert(records.end(), std::make_move_iterator(mine.begin()),
                   std::make_move_iterator(mine.end()));
  }
  const StudyDefinition study = definition_from(first.at("study"));
  sort_trials(records, study);
  const std::size_t expected = study.arms.size() * study.levels.size() * study.trials;
  write_trials_csv(out / "trials.csv", records);
  write_deviation_curves_csv(out / "deviation_curves.csv", records,
                             first.at("study").at("output_points").get<int>());
  write_summary_csv(out / "summary.csv", summarize(records));
  Json merged = first;
  merged["gaitlab_version"] = kVersion;
  merged["command"] = "merge";
  merged["run"] = {{"parts", parts},
                   {"shards", shards},
                   {"trials", records.size()},
                   {"complete", records.size() == expected},
                   {"wall_time_s_summed", seconds}};
  write_json_file(out / "study.json", merged);
  std::printf(
      "merge: %zu parts, %zu of %zu trials%s; wrote %s/{trials.csv, summary.csv, study.json}\n",
      parts.size(), records.size(), expected, records.size() == expected ? "" : " (incomplete)",
      out.c_str());
  return kExitOk;
}

}  // namespace

Command merge_command() {
  return {"merge", "combine the shards of a study (gaitlab study --shard I/N)", options, run,
          "parts"};
}

}  // namespace gaitlab::cli
