#include "cli/command.hpp"
#include "options/ini_sections.hpp"
#include "options/parameter_file.hpp"
#include "version.hpp"

namespace gaitlab::cli {

ResultRecord Context::record(const std::string& command, std::optional<std::uint64_t> seed,
                             std::vector<InputFile> inputs) const {
  ResultRecord r;
  r.version = kVersion;
  r.command = command;
  r.command_line = command_line;
  if (config) r.config_file = config->string();
  r.seed = seed;
  r.inputs = std::move(inputs);
  return r;
}

std::vector<InputPath> Context::reads(std::vector<InputPath> inputs,
                                      const std::vector<InputFile>& files) const {
  if (config) inputs.push_back({"config", *config});
  for (const InputFile& f : files) inputs.push_back({f.role, f.path});
  return inputs;
}

po::options_description model_options() {
  po::options_description o("Model");
  o.add_options()("params", po::value<std::string>()->value_name("FILE"),
                  "INI file whose [model] section overrides the paper's parameters "
                  "(default: the --config file's [model] section, else the paper's values)");
  return o;
}

ModelSource model_from(const po::variables_map& options, const Context& context) {
  if (options.count("params")) {
    const std::string file = options["params"].as<std::string>();
    return {FiveLinkModel(read_parameter_file(file)), {input_file("params", file)}};
  }
  if (context.config && config_has_section(*context.config, "model")) {
    return {FiveLinkModel(read_parameter_file(*context.config)),
            {input_file("params", *context.config)}};
  }
  return {FiveLinkModel(), {}};
}

}  // namespace gaitlab::cli
