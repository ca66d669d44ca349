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

#include "io/content_hash.hpp"
#include "io/json_file.hpp"

namespace gaitlab {

struct InputFile {
  std::string role;  // "plan", "study_file", "torques", "kinematics", "params", "part"
  std::string path;
  std::string sha1;  // of the file's bytes, 40 hex digits
};
// Reads and hashes the file; throws std::runtime_error naming it if it
// cannot be read, and FileError when a gaitlab record beside it (its
// record_path_of) lists it with another hash: the set was not published
// whole (a kill between its renames) or the file changed since.
InputFile input_file(std::string role, const std::filesystem::path& path);
// SHA-1 of bytes, 40 hex digits (Boost.UUID's implementation).
std::string sha1_hex(const std::string& bytes);

// A file published with a record beside it (`inverse`, `simulate`: the
// trajectory and events beside OUT.json), by its name in that directory,
// with a 64-bit XXH3 of its bytes (io/content_hash.hpp: a check that the
// file is the one the record was written with, not a signature; SHA-1 of
// `inverse`'s 25 MB cost 30 ms). A reader of the file checks it against the
// record (input_file): a run killed between the set's renames leaves a
// record that does not match (issue 35, D3).
struct OutputFile {
  std::string file;  // the name, e.g. "o.csv"
  std::string xxh3;  // 16 hex digits
};
// The hash of `written` (a temporary, read back), recorded under `final`'s
// name; or of the bytes a writer fed to `hash` as it wrote them.
OutputFile output_file(const std::filesystem::path& written, const std::filesystem::path& final);
OutputFile output_file(const ContentHash& hash, const std::filesystem::path& final);
// The record of a result file OUT: OUT with ".json" (OUT.record.json for a
// .json OUT).
std::filesystem::path record_path_of(const std::filesystem::path& out);

struct ResultRecord {
  std::string version;  // gaitlab's, "0.1.0 (abc123)"
  std::string command;  // "optimize"
  std::vector<std::string> command_line;
  std::optional<std::string> config_file;  // --config FILE
  std::optional<std::uint64_t> seed;
  Json settings = Json::object();  // the resolved settings
  std::vector<InputFile> inputs;
  std::vector<OutputFile> outputs;  // files published beside the record, if any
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
