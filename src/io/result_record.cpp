#include "io/result_record.hpp"

#include <boost/uuid/detail/sha1.hpp>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace gaitlab {

std::string sha1_hex(const std::string& bytes) {
  boost::uuids::detail::sha1 sha;
  sha.process_bytes(bytes.data(), bytes.size());
  boost::uuids::detail::sha1::digest_type digest;
  sha.get_digest(digest);
  char hex[41];
  for (int i = 0; i < 5; ++i) std::snprintf(hex + 8 * i, 9, "%08x", digest[i]);
  return std::string(hex, 40);
}

InputFile input_file(std::string role, const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot read the input to hash it");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return {std::move(role), path.string(), sha1_hex(bytes.str())};
}

Json record_json(const ResultRecord& r) {
  Json inputs = Json::array();
  for (const InputFile& f : r.inputs) {
    inputs.push_back({{"role", f.role}, {"path", f.path}, {"sha1", f.sha1}});
  }
  return {{"gaitlab_version", r.version},
          {"command", r.command},
          {"command_line", r.command_line},
          {"config_file", r.config_file ? Json(*r.config_file) : Json(nullptr)},
          {"seed", r.seed ? Json(*r.seed) : Json(nullptr)},
          {"settings", r.settings},
          {"inputs", inputs}};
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
