// A study's results as the report reads them: study.json (its record, the
// study as resolved, the floors) and summary.csv indexed by (arm, level,
// metric). Levels are the study's own doubles, and summary.csv writes them in
// shortest round-trip form, so a level read back compares equal to its own.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "io/json_file.hpp"
#include "io/result_record.hpp"

namespace gaitlab {

struct StudySummary {
  explicit StudySummary(const std::filesystem::path& dir);

  // A cell of summary.csv (field: mean, median, p95, rate, ...); empty when
  // the row or the cell is missing.
  std::optional<double> get(const std::string& arm, double level, const std::string& metric,
                            const std::string& field) const;
  // The same cell as written ("NaN" when missing or empty), for data files.
  std::string cell(const std::string& arm, double level, const std::string& metric,
                   const std::string& field) const;
  std::vector<std::string> arms_on(const std::string& side) const;  // "direct", "inverse"
  // The study as resolved (its record's settings).
  const Json& study() const { return provenance.settings.at("study"); }
  // "Units: UNITS. N trials per arm and level, seed S. From gaitlab study ..."
  std::string note(const std::string& units) const;

  Json record;  // study.json
  ResultRecord provenance;
  std::vector<std::string> arms;  // in the study's order
  std::map<std::string, std::string> side;
  std::vector<double> levels;

 private:
  std::map<std::tuple<std::string, double, std::string>, std::vector<std::string>> rows_;
  std::map<std::string, std::size_t> column_;
};

}  // namespace gaitlab
