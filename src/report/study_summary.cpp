#include "report/study_summary.hpp"

#include "io/text_csv.hpp"

namespace gaitlab {

StudySummary::StudySummary(const std::filesystem::path& dir) {
  record = read_json_file(dir / "study.json");
  provenance = read_record(record, (dir / "study.json").string());
  const TextTable t = read_text_csv(dir / "summary.csv");
  for (std::size_t i = 0; i < t.columns.size(); ++i) column_[t.columns[i]] = i;
  for (const Json& arm : study().at("arms")) {
    arms.push_back(arm.at("name").get<std::string>());
    side[arms.back()] = arm.at("side").get<std::string>();
  }
  levels = study().at("levels").get<std::vector<double>>();
  for (const auto& row : t.rows) {
    rows_[{row[column_.at("arm")], std::stod(row[column_.at("level")]),
           row[column_.at("metric")]}] = row;
  }
}

std::optional<double> StudySummary::get(const std::string& arm, double level,
                                        const std::string& metric, const std::string& field) const {
  const auto it = rows_.find({arm, level, metric});
  if (it == rows_.end()) return std::nullopt;
  const std::string& cell = it->second[column_.at(field)];
  if (cell.empty()) return std::nullopt;
  return std::stod(cell);
}

std::string StudySummary::cell(const std::string& arm, double level, const std::string& metric,
                               const std::string& field) const {
  const auto it = rows_.find({arm, level, metric});
  if (it == rows_.end()) return "NaN";
  const std::string& c = it->second[column_.at(field)];
  return c.empty() ? "NaN" : c;
}

std::vector<std::string> StudySummary::arms_on(const std::string& s) const {
  std::vector<std::string> out;
  for (const std::string& a : arms) {
    if (side.at(a) == s) out.push_back(a);
  }
  return out;
}

std::string StudySummary::note(const std::string& units) const {
  return "Units: " + units + ". " + std::to_string(study().at("trials").get<int>()) +
         " trials per arm and level, seed " +
         std::to_string(study().at("seed").get<std::uint64_t>()) + ". " +
         provenance_text(provenance, "From gaitlab study");
}

}  // namespace gaitlab
