// OpenSim's Storage text format, the container of its .mot motions and .sto
// results (OpenSim documentation, "Storage (.sto) files" and "Motion (.mot)
// files"): a header ending in a line `endheader` (an optional name on the
// first line; key=value lines such as version, nRows, nColumns, inDegrees,
// DataType, OpenSimVersion; and free text), one line of column names, the
// first of them `time`, then one row of numbers per time. Cells are
// separated by tabs or spaces.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "io/numeric_csv.hpp"

namespace gaitlab {

struct OpenSimTable {
  std::string name;  // the first header line when it is not key=value ("" if none)
  std::vector<std::pair<std::string, std::string>> header;  // key=value lines, in file order
  bool in_degrees = false;  // inDegrees=yes; without the line, OpenSim reads radians
  NumericTable data;        // columns ("time", ...) and rows
};

// At most this many rows are read (the bound of every sampled input).
inline constexpr std::size_t kMaxOpenSimRows = 10'000'000;

// Throws FileError "FILE:LINE: ..." for a missing `endheader`, an inDegrees
// other than yes/no, an nRows or nColumns that is not a whole number or does
// not match the data, a first column other than `time`, a repeated column, a
// row with the wrong number of cells, a cell that is not a finite number, or
// no data rows.
OpenSimTable read_opensim_table(const std::filesystem::path& path);

// Writes atomically: the name line, version=1, nRows, nColumns, inDegrees,
// the table's other header lines, endheader, then tab-separated columns with
// every number in its shortest round-trip form (so a table reads back
// bit for bit).
void write_opensim_table(const std::filesystem::path& path, const OpenSimTable& table);

}  // namespace gaitlab
