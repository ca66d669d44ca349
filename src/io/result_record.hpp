// The record every result file carries: which gaitlab made it, the command
// line, the settings as resolved (library names, units in the keys), the
// seed, and every input file with a hash of its contents. Written by one
// helper (record_json) under the key "record" of each result's JSON, and
// read back by one reader (read_record): tables and figures read named
// fields of it, never a command's option names.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/json_file.hpp"

namespace gaitlab {

struct InputFile {
  std::string role;  // "plan", "study_file", "torques", "kinematics", "params", "part"
  std::string path;
  std::string sha1;  // of the file's bytes, 40 hex digits
};
// Reads and hashes the file; throws std::runtime_error naming it if it
// cannot be read.
InputFile input_file(std::string role, const std::filesystem::path& path);
// SHA-1 of bytes, 40 hex digits (Boost.UUID's implementation).
std::string sha1_hex(const std::string& bytes);

struct ResultRecord {
  std::string version;  // gaitlab's, "0.1.0 (abc123)"
  std::string command;  // "optimize"
  std::vector<std::string> command_line;
  std::optional<std::string> config_file;  // --config FILE
  std::optional<std::uint64_t> seed;
  Json settings = Json::object();  // the resolved settings
  std::vector<InputFile> inputs;
};

// {"gaitlab_version", "command", "command_line", "config_file", "seed",
//  "settings", "inputs": [{"role", "path", "sha1"}]}
Json record_json(const ResultRecord& record);
// The "record" of a result file's JSON; throws std::runtime_error naming
// `where` if it has none or it is malformed.
ResultRecord read_record(const Json& result, const std::string& where);

// "WHAT, config FILE, study FILE; gaitlab VERSION" (the parts it has), for a
// table's note: `what` says which command made it ("From gaitlab study").
std::string provenance_text(const ResultRecord& record, const std::string& what);

}  // namespace gaitlab
