#include "cli/command.hpp"
#include "cli/config_file.hpp"
#include "io/numeric_csv.hpp"
#include "io/parameter_file.hpp"

namespace gaitlab::cli {

po::typed_value<double>* number_with_default(double value) {
  return po::value<double>()->default_value(value, format_double(value));
}

po::options_description model_options() {
  po::options_description o("Model");
  o.add_options()("params", po::value<std::string>()->value_name("FILE"),
                  "INI file whose [model] section overrides the paper's parameters "
                  "(default: the --config file's [model] section, else the paper's values)");
  return o;
}

FiveLinkModel model_from(const po::variables_map& options, const Context& context) {
  if (options.count("params")) {
    return FiveLinkModel(read_parameter_file(options["params"].as<std::string>()));
  }
  if (context.config && config_has_section(*context.config, "model")) {
    return FiveLinkModel(read_parameter_file(*context.config));
  }
  return FiveLinkModel();
}

}  // namespace gaitlab::cli
