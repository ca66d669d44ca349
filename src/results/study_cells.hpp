// The cells of a study's CSV files as their readers parse them (trials.csv,
// deviation_curves.csv, and summary.csv in a merge): every error names the
// file, the row and the column, on one line.
#pragma once

#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>

#include "io/file_error.hpp"
#include "io/text_csv.hpp"
#include "util/format_double.hpp"

namespace gaitlab {

// A number's cell as the writers write it: the shortest text that reads
// back to the same double; "" when there is none.
inline std::string cell(const std::optional<double>& v) { return v ? format_double(*v) : ""; }

// A cell's number: its whole text, from_chars (no locale, no "0x", no
// trailing text); "" when the cell is empty. where() names the cell, called
// only for the error (merges read millions of cells).
template <typename Where>
std::optional<double> cell_number(const std::string& s, const Where& where) {
  if (s.empty()) return std::nullopt;
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) {
    throw FileError(where() + ": '" + one_line(s) + "' is not a finite number");
  }
  return v;
}

// An index cell (level_index, trial): a whole number 0 .. 2^31 - 1, checked
// before the cast (1e300 or -1 cast to int is undefined).
template <typename Where>
int cell_index(const std::string& s, const Where& where) {
  int v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || v < 0) {
    throw FileError(where() + ": '" + one_line(s) +
                    "' is not an index (a whole number 0 .. 2147483647)");
  }
  return v;
}

// "PATH: data row N, column 'NAME'", for a cell's error.
inline std::string cell_place(const std::filesystem::path& path, std::size_t row,
                              const std::string& column) {
  return path.string() + ": data row " + std::to_string(row) + ", column '" + one_line(column) +
         "'";
}

}  // namespace gaitlab
