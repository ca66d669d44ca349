#include "io/numeric_csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string_view>
#include <unordered_set>

#include "io/atomic_file.hpp"
#include "util/trim.hpp"

namespace gaitlab {
namespace {

std::vector<std::string_view> split_cells(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return cells;
}

}  // namespace

std::optional<std::size_t> NumericTable::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return i;
  }
  return std::nullopt;
}

NumericTable read_numeric_csv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open for reading");
  const auto where = [&](std::size_t line) { return path.string() + ":" + std::to_string(line); };

  NumericTable table;
  std::unordered_set<std::string> seen;  // the header's names, for duplicates
  std::string line;
  std::size_t line_number = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_number;
    // A UTF-8 byte-order mark (some spreadsheets write one) is no part of
    // the first column's name.
    if (line_number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (trim(line).empty()) continue;
    const std::vector<std::string_view> cells = split_cells(line);
    if (!have_header) {
      for (std::string_view c : cells) {
        if (c.empty())
          throw std::runtime_error(where(line_number) + ": empty column name in header");
        if (!seen.insert(std::string(c)).second) {
          throw std::runtime_error(where(line_number) + ": column '" + std::string(c) +
                                   "' appears twice in the header");
        }
        table.columns.emplace_back(c);
      }
      have_header = true;
      continue;
    }
    if (cells.size() != table.columns.size()) {
      throw std::runtime_error(where(line_number) + ": " + std::to_string(cells.size()) +
                               " cells, but the header has " +
                               std::to_string(table.columns.size()) + " columns");
    }
    std::vector<double> row(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const std::string_view c = cells[i];
      const auto [end, ec] = std::from_chars(c.data(), c.data() + c.size(), row[i]);
      if (ec != std::errc() || end != c.data() + c.size() || !std::isfinite(row[i]) || c.empty()) {
        throw std::runtime_error(where(line_number) + ": column '" + table.columns[i] + "': '" +
                                 std::string(c) + "' is not a finite number");
      }
    }
    table.rows.push_back(std::move(row));
    table.line_numbers.push_back(line_number);
  }
  if (in.bad()) throw std::runtime_error(path.string() + ": read error");
  if (!have_header)
    throw std::runtime_error(path.string() + ": empty file, expected a header line");
  return table;
}

void write_numeric_csv(const std::filesystem::path& path, const NumericTable& table) {
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    if (table.rows[r].size() != table.columns.size()) {
      throw std::logic_error("write_numeric_csv: row " + std::to_string(r) + " has " +
                             std::to_string(table.rows[r].size()) + " cells for " +
                             std::to_string(table.columns.size()) + " columns");
    }
    // The reader refuses non-finite cells, so the writer must not make them.
    for (std::size_t i = 0; i < table.columns.size(); ++i) {
      if (!std::isfinite(table.rows[r][i])) {
        throw std::runtime_error("cannot write " + path.string() + ": row " +
                                 std::to_string(r + 1) + ", column '" + table.columns[i] + "' is " +
                                 format_double(table.rows[r][i]));
      }
    }
  }
  write_file_atomically(path, [&](std::ostream& out) {
    for (std::size_t i = 0; i < table.columns.size(); ++i) {
      out << (i ? "," : "") << table.columns[i];
    }
    out << '\n';
    std::string line;
    for (const std::vector<double>& row : table.rows) {
      line.clear();
      char buf[32];
      for (std::size_t i = 0; i < row.size(); ++i) {
        if (i) line += ',';
        line.append(buf, std::to_chars(buf, buf + sizeof buf, row[i]).ptr);
      }
      line += '\n';
      out << line;
    }
  });
}

}  // namespace gaitlab
