#include "options/ini_sections.hpp"

#include <sstream>

#include <stdexcept>
#include "io/file_error.hpp"
#include "io/input_file_check.hpp"
#include "options/option_error_text.hpp"

namespace gaitlab {

namespace po = boost::program_options;

void store_config_section(const std::filesystem::path& file, const std::string& section,
                          const po::options_description& options, po::variables_map& vm) {
  if (!std::filesystem::is_regular_file(file)) require_input_file(file, kMaxDocumentBytes);
  if (!std::filesystem::exists(file)) {
    throw FileError(file.string() + ": cannot open config file (not a readable file)");
  }
  std::istringstream in(read_document_text(file));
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
        throw FileError("[" + section + "] " + o.string_key + ": not an option of [" + section +
                        "]");
      }
      o.unregistered = false;
      mine.options.push_back(std::move(o));
    }
    po::store(mine, vm);
  } catch (const po::error& e) {
    throw FileError(file.string() + ": " + safe_what(e));
  } catch (const FileError& e) {
    throw FileError(file.string() + ": " + e.what());
  }
}

bool config_has_section(const std::filesystem::path& file, const std::string& section) {
  std::istringstream in(read_document_text(file));
  std::string line;
  const std::string header = "[" + section + "]";
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line.compare(first, header.size(), header) == 0) return true;
  }
  return false;
}

std::vector<std::string> section_names(const std::filesystem::path& file,
                                       const std::string& prefix) {
  std::istringstream in(read_document_text(file));
  std::vector<std::string> names;
  std::string line;
  const std::string header = "[" + prefix;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line.compare(first, header.size(), header) != 0) continue;
    const auto close = line.find(']', first);
    if (close != std::string::npos) {
      names.push_back(line.substr(first + header.size(), close - first - header.size()));
    }
  }
  return names;
}

}  // namespace gaitlab
