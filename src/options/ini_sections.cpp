#include "options/ini_sections.hpp"

#include <sstream>
#include <stdexcept>

#include "io/file_error.hpp"
#include "io/input_file_check.hpp"
#include "options/option_error_text.hpp"

namespace gaitlab {

namespace po = boost::program_options;

IniSections IniSections::from_file(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) require_input_file(file, kMaxDocumentBytes);
  if (!std::filesystem::exists(file)) {
    throw FileError(file.string() + ": cannot open config file (not a readable file)");
  }
  IniSections ini;
  ini.source_ = file.string();
  ini.text_ = read_document_text(file);
  return ini;
}

IniSections::IniSections(std::string source, std::vector<std::pair<std::string, Entries>> sections)
    : source_(std::move(source)), sections_(std::move(sections)) {}

bool IniSections::has(const std::string& section) const {
  for (const std::string& name : names("")) {
    if (name == section) return true;
  }
  return false;
}

std::vector<std::string> IniSections::names(const std::string& prefix) const {
  std::vector<std::string> out;
  if (!text_) {
    for (const auto& [name, entries] : sections_) {
      if (name.rfind(prefix, 0) == 0) out.push_back(name.substr(prefix.size()));
    }
    return out;
  }
  std::istringstream in(*text_);
  std::string line;
  const std::string header = "[" + prefix;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line.compare(first, header.size(), header) != 0) continue;
    const auto close = line.find(']', first);
    if (close != std::string::npos) {
      out.push_back(line.substr(first + header.size(), close - first - header.size()));
    }
  }
  return out;
}

void IniSections::store(const std::string& section, const po::options_description& options,
                        po::variables_map& vm) const {
  try {
    // The section's entries under their bare names: from a file, every
    // entry parsed with no options declared comes back unregistered as
    // "section.key".
    std::vector<po::option> entries;
    const std::string prefix = section + ".";
    if (text_) {
      std::istringstream in(*text_);
      const po::options_description none;
      for (po::option o : po::parse_config_file(in, none, /*allow_unregistered=*/true).options) {
        if (o.string_key.rfind(prefix, 0) != 0) continue;
        o.string_key.erase(0, prefix.size());
        entries.push_back(std::move(o));
      }
    } else {
      for (const auto& [name, keys] : sections_) {
        if (name != section) continue;
        for (const auto& [key, value] : keys) {
          po::option o(key, {value});
          o.original_tokens = {prefix + key, value};  // as parse_config_file records an entry
          entries.push_back(std::move(o));
        }
      }
    }
    po::parsed_options mine(&options);
    for (po::option& o : entries) {
      if (!options.find_nothrow(o.string_key, /*approx=*/false)) {
        throw FileError("[" + section + "] " + o.string_key + ": not an option of [" + section +
                        "]");
      }
      o.unregistered = false;
      mine.options.push_back(std::move(o));
    }
    po::store(mine, vm);
  } catch (const po::error& e) {
    throw FileError(source_ + ": " + safe_what(e));
  } catch (const FileError& e) {
    throw FileError(source_ + ": " + e.what());
  }
}

void store_config_section(const std::filesystem::path& file, const std::string& section,
                          const po::options_description& options, po::variables_map& vm) {
  IniSections::from_file(file).store(section, options, vm);
}

bool config_has_section(const std::filesystem::path& file, const std::string& section) {
  return IniSections::from_file(file).has(section);
}

std::vector<std::string> section_names(const std::filesystem::path& file,
                                       const std::string& prefix) {
  return IniSections::from_file(file).names(prefix);
}

}  // namespace gaitlab
