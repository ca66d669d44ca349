#include "options/parameter_file.hpp"

#include <boost/program_options.hpp>

#include <sstream>
#include <stdexcept>
#include <string>
#include "io/file_error.hpp"
#include "io/input_file_check.hpp"
#include "options/option_error_text.hpp"

namespace gaitlab {

namespace po = boost::program_options;

ModelParameters read_parameter_file(const std::filesystem::path& path) {
  const std::string file = path.string();
  require_input_file(path, kMaxDocumentBytes);  // before the open: a FIFO's would wait
  if (!std::filesystem::is_regular_file(path)) {
    throw FileError(file + ": cannot open parameter file (not a readable file)");
  }
  const std::string text = read_document_text(path);  // a byte-order mark skipped
  std::istringstream in(text);
  // The parameters live in [model]; a file without that section (a typo in
  // its header, another kind of file) would silently give the paper's.
  {
    std::istringstream scan(text);
    bool found = false;
    for (std::string line; !found && std::getline(scan, line);) {
      const auto first = line.find_first_not_of(" \t");
      found = first != std::string::npos && line.compare(first, 7, "[model]") == 0;
    }
    if (!found) throw FileError(file + ": no [model] section (the parameters go there)");
  }

  po::options_description description;
  description.add_options()("model.defaults", po::value<std::string>()->default_value("paper"));
  for (const ParameterField& f : all_parameter_fields()) {
    description.add_options()(("model." + std::string(f.key)).c_str(), po::value<double>(),
                              f.meaning);
  }

  ModelParameters p;
  try {
    const po::parsed_options parsed =
        po::parse_config_file(in, description, /*allow_unregistered=*/true);
    for (const po::option& o : parsed.options) {
      if (o.unregistered && o.string_key.rfind("model.", 0) == 0) {
        throw std::runtime_error(
            "unknown model parameter '" + o.string_key +
            "' (known: L0-L5, D1-D4, D6, M1-M4, M6, I1-I4, I6, g, heel0, heel5, mu, defaults)");
      }
    }
    po::variables_map vm;
    po::store(parsed, vm);
    po::notify(vm);

    const std::string defaults = vm["model.defaults"].as<std::string>();
    if (defaults != "paper" && defaults != "none") {
      throw std::runtime_error("model.defaults = " + defaults + ": expected 'paper' or 'none'");
    }
    for (const ParameterField& f : parameter_fields()) {
      const std::string key = "model." + std::string(f.key);
      if (vm.count(key)) {
        p.*f.member = vm[key].as<double>();
      } else if (defaults == "none") {
        throw std::runtime_error("missing key " + key + " (" + f.meaning + ", " + f.unit +
                                 "), required because model.defaults = none");
      }
    }
    // The feet's contact keys keep their defaults even under `none`: files
    // written before the keys existed stay valid (docs/model.md).
    for (const ParameterField& f : contact_parameter_fields()) {
      const std::string key = "model." + std::string(f.key);
      if (vm.count(key)) p.*f.member = vm[key].as<double>();
    }
    validate(p);
  } catch (const po::error& e) {
    throw FileError(file + ": " + safe_what(e));
  } catch (const std::exception& e) {  // ours or validate's: named with the file
    throw FileError(file + ": " + e.what());
  }
  return p;
}

}  // namespace gaitlab
