// A CSV file of numbers under one header line: the container that the
// trajectory, sweep and study files are read from and written to. Every cell
// is a finite number; anything else is refused with the file and line.
#pragma once

#include "util/format_double.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gaitlab {

struct NumericTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;  // each of columns.size() cells
  std::vector<std::size_t> line_numbers;  // 1-based source line of each row (0 if not read)

  std::optional<std::size_t> column_index(const std::string& name) const;
};

// Throws std::runtime_error "FILE:LINE: ..." when the file cannot be read,
// has no header, a row has the wrong number of cells, a cell is not a finite
// number, or a column name repeats. Blank lines are skipped; CRLF accepted.
NumericTable read_numeric_csv(const std::filesystem::path& path);

// Writes header and rows atomically (refusing a non-finite cell), numbers in their shortest form
// that reads back to the same double (spec: "full double precision").
void write_numeric_csv(const std::filesystem::path& path, const NumericTable& table);

}  // namespace gaitlab
