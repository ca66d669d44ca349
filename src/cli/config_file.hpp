// Any command-line option may come from an INI file: the [COMMAND] section of
// the file given by --config supplies what the command line did not.
#pragma once

#include <boost/program_options.hpp>
#include <filesystem>
#include <string>

namespace gaitlab::cli {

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

}  // namespace gaitlab::cli
