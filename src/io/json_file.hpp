// JSON result files (summary.json, study.json): written whole or not at all,
// read with the file named in any error.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "io/file_error.hpp"

namespace gaitlab {

using Json = nlohmann::ordered_json;  // keys in the order they were written: readable files

void write_json_file(const std::filesystem::path& path, const Json& json);

// The file's JSON object; FileError "PATH: cannot open", "PATH: <the
// parser's message>" or "PATH: not a JSON object ...".
Json read_json_file(const std::filesystem::path& path);

// nlohmann's message without its "[json.exception.type_error.302] " tag.
std::string json_error_text(const Json::exception& e);

// f(), with an error in a JSON file's content (a missing key, a wrong type,
// a value a check refused) named with the file:
// FileError("PATH: key 'shard' not found").
template <typename F>
auto named_with_file(const std::filesystem::path& path, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const FileError&) {
    throw;
  } catch (const Json::exception& e) {
    throw FileError(path.string() + ": " + json_error_text(e));
  } catch (const std::exception& e) {
    throw FileError(path.string() + ": " + e.what());
  }
}

}  // namespace gaitlab
