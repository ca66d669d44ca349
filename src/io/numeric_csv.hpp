// A CSV file of numbers under one header line: the container that the
// trajectory, sweep and study files are read from and written to. Every cell
// is a finite number; anything else is refused with the file and line.
//
// The cells are held in one block, row after row, so a 48,000-row trajectory
// costs one allocation, not one per row; the reader parses and the writer
// formats in slices of rows on up to `threads` threads, with the same result
// (bytes and errors) at every thread count.
#pragma once

#include "util/format_double.hpp"

#include <cstddef>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace gaitlab {

class ContentHash;

struct NumericTable {
  std::vector<std::string> columns;
  std::vector<double> cells;              // row_count() x columns.size(), row after row
  std::vector<std::size_t> line_numbers;  // 1-based source line of each row (empty if not read)

  std::optional<std::size_t> column_index(const std::string& name) const;

  std::size_t row_count() const { return columns.empty() ? 0 : cells.size() / columns.size(); }
  std::span<const double> row(std::size_t r) const {
    return {cells.data() + r * columns.size(), columns.size()};
  }
  std::span<double> row(std::size_t r) {
    return {cells.data() + r * columns.size(), columns.size()};
  }
  // Every row in order, each a span of columns.size() cells:
  // for (std::span<const double> row : table.rows()).
  class RowIterator {
   public:
    RowIterator(const NumericTable& table, std::size_t row) : table_(&table), row_(row) {}
    std::span<const double> operator*() const { return table_->row(row_); }
    RowIterator& operator++() {
      ++row_;
      return *this;
    }
    bool operator==(const RowIterator&) const = default;

   private:
    const NumericTable* table_;
    std::size_t row_;
  };
  struct Rows {
    const NumericTable& table;
    RowIterator begin() const { return {table, 0}; }
    RowIterator end() const { return {table, table.row_count()}; }
  };
  Rows rows() const { return {*this}; }
  // Appends a row; throws std::logic_error unless it has columns.size() cells.
  void add_row(std::span<const double> values);
  void add_row(std::initializer_list<double> values) {
    add_row(std::span(values.begin(), values.size()));
  }
};

// Throws std::runtime_error "FILE:LINE: ..." when the file cannot be read,
// has no header, a row has the wrong number of cells, a cell is not a finite
// number, or a column name repeats (the first such line in the file). Blank
// lines are skipped; CRLF accepted. threads: 0 for every core.
NumericTable read_numeric_csv(const std::filesystem::path& path, unsigned threads = 1);

// Writes header and rows atomically (refusing a non-finite cell), numbers in their shortest form
// that reads back to the same double (spec: "full double precision"). threads: 0 for every core.
void write_numeric_csv(const std::filesystem::path& path, const NumericTable& table,
                       unsigned threads = 1);

// The same for rows that are not held as a table: row(r, cells) fills row
// r's columns.size() cells. It is called from the writing threads, in any
// order, so it must only read shared data.
using RowSource = std::function<void(std::size_t row, std::span<double> cells)>;
// With `hash`, every byte written is fed to it, in order (a record's
// OutputFile of the file without reading it back).
void write_numeric_csv(const std::filesystem::path& path, const std::vector<std::string>& columns,
                       std::size_t rows, const RowSource& row, unsigned threads = 1,
                       ContentHash* hash = nullptr);

}  // namespace gaitlab
