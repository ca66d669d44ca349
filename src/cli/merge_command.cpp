// gaitlab merge: the parts of a sharded study back into one.
#include <cstdio>
#include <filesystem>

#include "cli/command.hpp"
#include "io/result_directory.hpp"
#include "results/study_merge.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  po::options_description o("gaitlab merge DIR...: combine the shards of one study");
  o.add_options()("parts", po::value<std::vector<std::string>>()->required()->value_name("DIR"),
                  "output directories of gaitlab study --shard I/N")(
      "out", po::value<std::string>()->required()->value_name("DIR"), "merged output directory")(
      "allow-incomplete", po::bool_switch(),
      "merge the parts given even when shards are missing (study.json lists them)");
  return o;
}

int run(const po::variables_map& vm, const Context& context) {
  const std::vector<std::string> names = vm["parts"].as<std::vector<std::string>>();
  const std::vector<std::filesystem::path> parts(names.begin(), names.end());
  const std::filesystem::path out = vm["out"].as<std::string>();
  std::vector<InputPath> reads;
  for (const std::filesystem::path& part : parts) reads.push_back({"part", part});
  ResultDirectory set(out, context.reads(reads));
  std::vector<InputFile> inputs;
  for (const std::filesystem::path& part : parts) {
    inputs.push_back(input_file("part", part / "trials.csv"));
  }
  const MergeSummary merged = merge_study_parts(
      parts, set.path(), context.record("merge", {}, inputs), vm["allow-incomplete"].as<bool>());
  set.commit();
  std::string missing;
  for (int i : merged.missing_shards) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  std::printf(
      "merge: %zu parts, %zu of %zu trials%s%s%s; wrote %s/{trials.csv, summary.csv, "
      "study.json}\n",
      parts.size(), merged.trials, merged.expected,
      merged.trials == merged.expected ? "" : " (incomplete",
      missing.empty() ? "" : ": shards missing ",
      merged.trials == merged.expected ? "" : (missing + ")").c_str(), out.c_str());
  return kExitOk;
}

}  // namespace

Command merge_command() {
  return {"merge", "combine the shards of a study (gaitlab study --shard I/N)", options, run,
          "parts"};
}

}  // namespace gaitlab::cli
