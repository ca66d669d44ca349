// JSON result files (summary.json, study.json): written whole or not at all,
// read with the file named in any error.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

namespace gaitlab {

using Json = nlohmann::ordered_json;  // keys in the order they were written: readable files

void write_json_file(const std::filesystem::path& path, const Json& json);

// The file's JSON; std::runtime_error "PATH: cannot open" or "PATH: <the
// parser's message>".
Json read_json_file(const std::filesystem::path& path);

}  // namespace gaitlab
