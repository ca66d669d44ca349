#include "cli/config_file.hpp"

#include <fstream>
#include <stdexcept>

namespace gaitlab::cli {

namespace po = boost::program_options;

void store_config_section(const std::filesystem::path& file, const std::string& section,
                          const po::options_description& options, po::variables_map& vm) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot open config file");
  try {
    // With no options declared, every entry comes back unregistered as
    // "section.key"; keep this section's entries under their bare names.
    const po::options_description none;
    const po::parsed_options all = po::parse_config_file(in, none, /*allow_unregistered=*/true);
    po::parsed_options mine(&options);
    const std::string prefix = section + ".";
    for (po::option o : all.options) {
      if (o.string_key.rfind(prefix, 0) != 0) continue;
      o.string_key.erase(0, prefix.size());
      if (!options.find_nothrow(o.string_key, /*approx=*/false)) {
        throw std::runtime_error("[" + section + "] " + o.string_key + ": not an option of '" +
                                 section + "' (see gaitlab " + section + " --help)");
      }
      o.unregistered = false;
      mine.options.push_back(std::move(o));
    }
    po::store(mine, vm);
  } catch (const std::exception& e) {  // po::error, or ours: both named with the file
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

bool config_has_section(const std::filesystem::path& file, const std::string& section) {
  std::ifstream in(file);
  std::string line;
  const std::string header = "[" + section + "]";
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line.compare(first, header.size(), header) == 0) return true;
  }
  return false;
}

}  // namespace gaitlab::cli
