// Publication tables from result files: a table as formatted cells with its
// title, units and provenance, rendered as Markdown, CSV or LaTeX (booktabs).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace gaitlab {

struct Table {
  std::string id;  // file stem: "speed_sweep"
  std::string title;
  std::vector<std::string> header;  // each column with its unit: "tf (s)"
  std::vector<std::vector<std::string>> rows;
  std::string note;  // units and the configs and versions that made it
};

enum class TableFormat { markdown, csv, latex };
TableFormat parse_table_format(const std::string& name);  // md, csv, tex
std::string table_extension(TableFormat f);               // "md", "csv", "tex"

std::string render(const Table& table, TableFormat format);

// Numbers to their significance: `digits` significant digits, no exponent
// between 1e-3 and 1e6, integers as integers; empty for no value.
std::string significant(std::optional<double> v, int digits = 4);
// A fraction to two decimals: "0.98".
std::string rate(std::optional<double> v);
// A rate with its interval: "0.98 [0.95, 1.00]".
std::string rate_with_interval(std::optional<double> rate, std::optional<double> low,
                               std::optional<double> high);

}  // namespace gaitlab
