// INI files whose sections hold options: the [COMMAND] section of a --config
// file supplies what the command line did not, and a study file's [study]
// and [arm.NAME] sections are read the same way.
#pragma once

#include <boost/program_options.hpp>
#include <filesystem>
#include <string>
#include <vector>

namespace gaitlab {

// Stores the entries of `section` in the INI file into vm, for options of
// `options`. Call after storing the command line: the first store wins, so
// the command line overrides the file. Throws std::runtime_error naming the
// file for an unreadable file, or an entry of `section` that is not an option
// of the command; entries of other sections are left to their own readers.
void store_config_section(const std::filesystem::path& file, const std::string& section,
                          const boost::program_options::options_description& options,
                          boost::program_options::variables_map& vm);

// True when the file has a [section] header.
bool config_has_section(const std::filesystem::path& file, const std::string& section);

// The names after `prefix` of the file's [PREFIXname] sections, in the order
// they appear ("arm." gives each study arm's name).
std::vector<std::string> section_names(const std::filesystem::path& file,
                                       const std::string& prefix);

}  // namespace gaitlab
