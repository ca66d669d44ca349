#include "io/opensim_table.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <string_view>
#include <unordered_set>

#include "io/atomic_file.hpp"
#include "io/file_error.hpp"
#include "io/input_file_check.hpp"
#include "util/trim.hpp"

namespace gaitlab {
namespace {

std::vector<std::string_view> split_whitespace(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) cells.push_back(line.substr(start, i - start));
  }
  return cells;
}

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

// A header count (nRows, nColumns): a whole number, digits only.
std::size_t header_count(std::string_view value, const std::string& where) {
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
  if (ec != std::errc() || end != value.data() + value.size()) {
    throw FileError(where + ": '" + std::string(value) + "' is not a whole number");
  }
  return n;
}

}  // namespace

OpenSimTable read_opensim_table(const std::filesystem::path& path) {
  require_input_file(path, kMaxTableBytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path.string() + ": cannot open for reading");
  OpenSimTable table;
  std::string line;
  std::size_t number = 0;
  std::optional<std::size_t> rows_said, columns_said;
  bool ended = false;
  while (std::getline(in, line)) {
    ++number;
    std::string_view text = line;
    if (number == 1 && text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
    text = trim(text);
    const std::string where = path.string() + ":" + std::to_string(number);
    if (text == "endheader") {
      ended = true;
      break;
    }
    const auto equals = text.find('=');
    const std::string_view key = trim(text.substr(0, equals));
    if (equals == std::string_view::npos || key.empty() ||
        key.find_first_of(" \t") != std::string_view::npos) {
      // A name (the first line) or free text ("Units are S.I. units ...").
      if (number == 1) table.name = std::string(text);
      continue;
    }
    const std::string_view value = trim(text.substr(equals + 1));
    if (key == "inDegrees") {
      const std::string v = lower(value);
      if (v != "yes" && v != "no") {
        throw FileError(where + ": inDegrees is '" + std::string(value) + "', not yes or no");
      }
      table.in_degrees = v == "yes";
    } else if (key == "nRows") {
      rows_said = header_count(value, where + ": nRows");
    } else if (key == "nColumns") {
      columns_said = header_count(value, where + ": nColumns");
    } else {
      table.header.emplace_back(std::string(key), std::string(value));
    }
  }
  if (!ended)
    throw FileError(path.string() + ": no 'endheader' line (not an OpenSim .mot or .sto)");

  // The column names.
  while (std::getline(in, line)) {
    ++number;
    if (!trim(line).empty()) break;
    line.clear();
  }
  const std::string names_where = path.string() + ":" + std::to_string(number);
  const std::vector<std::string_view> names = split_whitespace(line);
  if (names.empty()) throw FileError(names_where + ": no column names after 'endheader'");
  if (names.front() != "time") {
    throw FileError(names_where + ": the first column is '" + std::string(names.front()) +
                    "', not time");
  }
  std::unordered_set<std::string_view> seen;
  for (std::string_view n : names) {
    if (!seen.insert(n).second) {
      throw FileError(names_where + ": column '" + std::string(n) + "' appears twice");
    }
    table.data.columns.emplace_back(n);
  }
  if (columns_said && *columns_said != names.size()) {
    throw FileError(path.string() + ": the header says nColumns=" + std::to_string(*columns_said) +
                    ", the file has " + std::to_string(names.size()) + " columns");
  }

  while (std::getline(in, line)) {
    ++number;
    const std::vector<std::string_view> cells = split_whitespace(line);
    if (cells.empty()) continue;
    const std::string where = path.string() + ":" + std::to_string(number);
    if (cells.size() != names.size()) {
      throw FileError(where + ": " + std::to_string(cells.size()) + " cells, the header has " +
                      std::to_string(names.size()) + " columns");
    }
    if (table.data.row_count() == kMaxOpenSimRows) {
      throw FileError(where + ": more than " + std::to_string(kMaxOpenSimRows) + " rows");
    }
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string_view s = cells[c];
      double v = 0;
      const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
      if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
        throw FileError(where + ": column " + table.data.columns[c] + ": '" + std::string(s) +
                        "' is not a finite number");
      }
      table.data.cells.push_back(v);
    }
    table.data.line_numbers.push_back(number);
  }
  if (table.data.row_count() == 0) throw FileError(path.string() + ": no data rows");
  if (rows_said && *rows_said != table.data.row_count()) {
    throw FileError(path.string() + ": the header says nRows=" + std::to_string(*rows_said) +
                    ", the file has " + std::to_string(table.data.row_count()) + " rows");
  }
  return table;
}

void write_opensim_table(const std::filesystem::path& path, const OpenSimTable& table) {
  const std::size_t width = table.data.columns.size();
  if (width == 0 ? !table.data.cells.empty() : table.data.cells.size() % width != 0) {
    throw std::invalid_argument(path.string() + ": a row's length differs from the columns'");
  }
  for (double v : table.data.cells) {
    if (!std::isfinite(v)) throw std::invalid_argument(path.string() + ": a cell is not finite");
  }
  write_file_atomically(path, [&](std::ostream& out) {
    out << (table.name.empty() ? path.stem().string() : table.name) << '\n'
        << "version=1\n"
        << "nRows=" << table.data.row_count() << '\n'
        << "nColumns=" << table.data.columns.size() << '\n'
        << "inDegrees=" << (table.in_degrees ? "yes" : "no") << '\n';
    for (const auto& [key, value] : table.header) {
      if (key != "version") out << key << '=' << value << '\n';  // written above
    }
    out << "endheader\n";
    for (std::size_t c = 0; c < table.data.columns.size(); ++c) {
      out << (c ? "\t" : "") << table.data.columns[c];
    }
    out << '\n';
    for (const std::span<const double> row : table.data.rows()) {
      for (std::size_t c = 0; c < row.size(); ++c) out << (c ? "\t" : "") << format_double(row[c]);
      out << '\n';
    }
  });
}

}  // namespace gaitlab
