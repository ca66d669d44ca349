// CSV tables whose cells may be text or empty (study results: arm names,
// statuses, events that did not happen), whole (TextTable) or row by row
// (CsvReader, write_csv_line: files larger than memory). Cells holding a
// comma, a quote or a line break are quoted, quotes doubled (RFC 4180).
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iosfwd>
#include <string>
#include <vector>

namespace gaitlab {

struct TextTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const;  // throws std::runtime_error if absent
  bool has_column(const std::string& name) const;
};

// Throws std::runtime_error "FILE:LINE: ..." for an unreadable file, an
// unterminated quote or a row of the wrong length.
TextTable read_text_csv(const std::filesystem::path& path);
void write_text_csv(const std::filesystem::path& path, const TextTable& table);

// A cell as a message quotes it: its line breaks written as \n, so that the
// message stays one line (a quoted cell may hold line breaks).
std::string one_line(const std::string& text);

// One line of cells as write_text_csv writes it (for writers that stream
// their rows into write_file_atomically's stream).
void write_csv_line(std::ostream& out, const std::vector<std::string>& cells);

// A CSV file read row by row, by read_text_csv's rules and with its errors,
// holding one buffer and one row (files larger than memory).
class CsvReader {
 public:
  // Opens `path` and reads its header, through a buffer of `buffer_bytes`
  // (a merge holds two readers per part: a small buffer each).
  explicit CsvReader(const std::filesystem::path& path, std::size_t buffer_bytes = 1 << 16);
  const std::vector<std::string>& columns() const { return columns_; }
  // The next data row (blank lines skipped) into `row`; false at the end.
  bool next(std::vector<std::string>& row);

 private:
  bool read_row(std::vector<std::string>& row);  // any row; false at the end
  int get();                                     // the next byte, or -1
  int peek();

  std::filesystem::path path_;
  std::ifstream in_;
  std::vector<char> buffer_;
  std::size_t position_ = 0, filled_ = 0;
  std::size_t line_ = 1, row_line_ = 1;
  std::vector<std::string> columns_;
};

}  // namespace gaitlab
