#include "io/result_record.hpp"

#include <openssl/evp.h>

#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "io/content_hash.hpp"
#include "io/file_bytes.hpp"
#include "io/file_error.hpp"

namespace gaitlab {

namespace {

// libcrypto's SHA-1 over chunks fed by `feed(update)`, as 40 hex digits.
template <typename Feed>
std::string sha1_of(Feed&& feed) {
  const std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> context(EVP_MD_CTX_new(),
                                                                        &EVP_MD_CTX_free);
  if (!context || EVP_DigestInit_ex(context.get(), EVP_sha1(), nullptr) != 1) {
    throw std::runtime_error("libcrypto could not start a SHA-1");
  }
  feed([&](const char* data, std::size_t size) {
    if (EVP_DigestUpdate(context.get(), data, size) != 1) {
      throw std::runtime_error("libcrypto's SHA-1 failed");
    }
  });
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  if (EVP_DigestFinal_ex(context.get(), digest, &length) != 1 || length != 20) {
    throw std::runtime_error("libcrypto's SHA-1 failed");
  }
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex(40, '0');
  for (unsigned int i = 0; i < 20; ++i) {
    hex[2 * i] = kHex[digest[i] >> 4];
    hex[2 * i + 1] = kHex[digest[i] & 15];
  }
  return hex;
}

}  // namespace

namespace {

// A file that a record beside it lists with another hash was not published
// whole with it; a record that is no gaitlab record, or lists no outputs
// (a file of another kind that happens to sit there), says nothing.
void check_against_record(const std::filesystem::path& path, std::string_view bytes) {
  const std::filesystem::path record = record_path_of(path);
  std::error_code ec;
  if (record == path || !std::filesystem::is_regular_file(record, ec)) return;
  Json j;
  try {
    j = read_json_file(record);
  } catch (const std::exception&) {
    return;
  }
  if (!j.is_object() || !j.contains("record") || !j["record"].is_object() ||
      !j["record"].contains("outputs") || !j["record"]["outputs"].is_array()) {
    return;
  }
  for (const Json& o : j["record"]["outputs"]) {
    if (!o.is_object() || o.value("file", std::string()) != path.filename().string()) continue;
    if (o.value("xxh3", std::string()) != content_hash_hex(bytes)) {
      throw FileError(path.string() + ": does not match its record " + record.string() +
                      " (the run that wrote them was interrupted between the two, or the file "
                      "changed since): rerun the command that made it");
    }
  }
}

}  // namespace

std::string sha1_hex(const std::string& bytes) {
  return sha1_of([&](const auto& update) { update(bytes.data(), bytes.size()); });
}

InputFile input_file(std::string role, const std::filesystem::path& path) {
  // Mapped, not copied: a large input is hashed where the page cache holds it.
  const FileBytes bytes = [&] {
    try {
      return FileBytes(path);
    } catch (const std::runtime_error&) {
      throw std::runtime_error(path.string() + ": cannot read the input to hash it");
    }
  }();
  std::string sha1 =
      sha1_of([&](const auto& update) { update(bytes.view().data(), bytes.view().size()); });
  check_against_record(path, bytes.view());
  return {std::move(role), path.string(), std::move(sha1)};
}

OutputFile output_file(const std::filesystem::path& written, const std::filesystem::path& final) {
  const FileBytes bytes(written);
  return {final.filename().string(), content_hash_hex(bytes.view())};
}

OutputFile output_file(const ContentHash& hash, const std::filesystem::path& final) {
  return {final.filename().string(), hash.hex()};
}

std::filesystem::path record_path_of(const std::filesystem::path& out) {
  std::filesystem::path json = out;
  json.replace_extension(".json");
  if (json == out) json += ".record.json";
  return json;
}

Json record_json(const ResultRecord& r) {
  Json inputs = Json::array();
  for (const InputFile& f : r.inputs) {
    inputs.push_back({{"role", f.role}, {"path", f.path}, {"sha1", f.sha1}});
  }
  Json j = {{"gaitlab_version", r.version},
            {"command", r.command},
            {"command_line", r.command_line},
            {"config_file", r.config_file ? Json(*r.config_file) : Json(nullptr)},
            {"seed", r.seed ? Json(*r.seed) : Json(nullptr)},
            {"settings", r.settings},
            {"inputs", inputs}};
  if (!r.outputs.empty()) {
    Json outputs = Json::array();
    for (const OutputFile& f : r.outputs) outputs.push_back({{"file", f.file}, {"xxh3", f.xxh3}});
    j["outputs"] = outputs;
  }
  return j;
}

ResultRecord read_record(const Json& result, const std::string& where) {
  try {
    const Json& j = result.at("record");
    ResultRecord r;
    r.version = j.at("gaitlab_version").get<std::string>();
    r.command = j.at("command").get<std::string>();
    r.command_line = j.at("command_line").get<std::vector<std::string>>();
    if (!j.at("config_file").is_null()) r.config_file = j["config_file"].get<std::string>();
    if (!j.at("seed").is_null()) r.seed = j["seed"].get<std::uint64_t>();
    r.settings = j.at("settings");
    for (const Json& f : j.at("inputs")) {
      r.inputs.push_back({f.at("role").get<std::string>(), f.at("path").get<std::string>(),
                          f.at("sha1").get<std::string>()});
    }
    if (j.contains("outputs")) {
      for (const Json& f : j.at("outputs")) {
        r.outputs.push_back({f.at("file").get<std::string>(), f.at("xxh3").get<std::string>()});
      }
    }
    return r;
  } catch (const std::exception& e) {  // nlohmann's errors name the key
    throw std::runtime_error(where + ": not a gaitlab result record (" + e.what() + ")");
  }
}

std::string provenance_text(const ResultRecord& r, const std::string& what) {
  std::string s = what;
  if (r.config_file) s += ", config " + *r.config_file;
  for (const InputFile& f : r.inputs) {
    if (f.role == "study_file") s += ", study " + f.path;
  }
  return s + "; gaitlab " + r.version;
}

}  // namespace gaitlab
