// JSON result files (summary.json, study.json), written whole or not at all.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

namespace gaitlab {

using Json = nlohmann::ordered_json;  // keys in the order they were written: readable files

void write_json_file(const std::filesystem::path& path, const Json& json);

}  // namespace gaitlab
