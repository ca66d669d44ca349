// INI documents whose sections hold options: the [COMMAND] section of a
// --config file supplies what the command line did not, and a study file's
// [study] and [arm.NAME] sections are read the same way, from a file or
// from sections given in memory (the Python module's dict).
#pragma once

#include <boost/program_options.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gaitlab {

// The sections of one document, each message beginning with `source()`:
// the file's path, or the name given to sections in memory.
class IniSections {
 public:
  using Entries = std::vector<std::pair<std::string, std::string>>;  // key, value
  // The file's text, read once (a regular file within kMaxDocumentBytes,
  // else FileError).
  static IniSections from_file(const std::filesystem::path& file);
  // Sections in memory, in order; a value is the text a file would hold.
  IniSections(std::string source, std::vector<std::pair<std::string, Entries>> sections);

  const std::string& source() const { return source_; }
  // True when the document has a [section].
  bool has(const std::string& section) const;
  // The names after `prefix` of the [PREFIXname] sections, in order ("arm."
  // gives each study arm's name; "" every section).
  std::vector<std::string> names(const std::string& prefix) const;
  // Stores the entries of `section` into vm, for options of `options` (the
  // first store wins: store the command line first). Throws FileError
  // naming the source for a malformed document, or an entry of `section`
  // that is not an option; other sections are left to their readers.
  void store(const std::string& section, const boost::program_options::options_description& options,
             boost::program_options::variables_map& vm) const;

 private:
  IniSections() = default;
  std::string source_;
  std::optional<std::string> text_;                        // from a file
  std::vector<std::pair<std::string, Entries>> sections_;  // in memory
};

// The same on a file read for the call (a --config file).
void store_config_section(const std::filesystem::path& file, const std::string& section,
                          const boost::program_options::options_description& options,
                          boost::program_options::variables_map& vm);
bool config_has_section(const std::filesystem::path& file, const std::string& section);
std::vector<std::string> section_names(const std::filesystem::path& file,
                                       const std::string& prefix);

}  // namespace gaitlab
