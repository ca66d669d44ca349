#include "io/text_csv.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_set>

#include "io/atomic_file.hpp"
#include "io/file_error.hpp"
#include "io/input_file_check.hpp"

namespace gaitlab {
namespace {

void write_cell(std::ostream& out, const std::string& cell) {
  if (cell.find_first_of(",\"\n\r") == std::string::npos) {
    out << cell;
    return;
  }
  out << '"';
  for (char c : cell) out << (c == '"' ? "\"\"" : std::string(1, c));
  out << '"';
}

}  // namespace

std::size_t TextTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return i;
  }
  throw std::runtime_error("missing column '" + name + "'");
}

bool TextTable::has_column(const std::string& name) const {
  return std::find(columns.begin(), columns.end(), name) != columns.end();
}

std::string one_line(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else {
      out += c;
    }
  }
  return out;
}

CsvReader::CsvReader(const std::filesystem::path& path, std::size_t buffer_bytes)
    : path_(path), buffer_(std::max<std::size_t>(buffer_bytes, 64)) {
  // A regular file of any size: the reader streams it (a study's trials).
  require_input_file(path, std::numeric_limits<std::uintmax_t>::max());
  in_.rdbuf()->pubsetbuf(nullptr, 0);  // the reader's buffer is the only one
  in_.open(path, std::ios::binary);
  if (!in_) throw FileError(path.string() + ": cannot open for reading");
  if (peek() == 0xEF) {  // a UTF-8 byte-order mark
    const std::size_t at = position_;
    if (filled_ - at >= 3 && static_cast<unsigned char>(buffer_[at + 1]) == 0xBB &&
        static_cast<unsigned char>(buffer_[at + 2]) == 0xBF) {
      position_ += 3;
    }
  }
  std::vector<std::string> row;
  while (read_row(row)) {
    if (row.size() == 1 && row[0].empty()) continue;  // blank lines
    std::unordered_set<std::string> seen;             // one pass: a wide header stays linear
    for (const std::string& name : row) {
      if (!seen.insert(name).second) {
        throw FileError(path_.string() + ":" + std::to_string(row_line_) + ": column '" +
                        one_line(name) + "' appears twice in the header");
      }
    }
    columns_ = std::move(row);
    return;
  }
  throw FileError(path_.string() + ": empty file, expected a header line");
}

int CsvReader::peek() {
  if (position_ == filled_) {
    in_.read(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    filled_ = static_cast<std::size_t>(in_.gcount());
    position_ = 0;
    if (filled_ == 0) return -1;
  }
  return static_cast<unsigned char>(buffer_[position_]);
}

int CsvReader::get() {
  const int c = peek();
  if (c >= 0) ++position_;
  return c;
}

bool CsvReader::read_row(std::vector<std::string>& row) {
  row.clear();
  std::string cell;
  bool quoted = false, any = false;
  row_line_ = line_;
  for (int c; (c = get()) >= 0;) {
    any = true;
    if (quoted) {
      if (c == '"' && peek() == '"') {
        cell += '"';
        get();
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line_;
        cell += static_cast<char>(c);
      }
    } else if (c == '"' && cell.empty()) {
      quoted = true;
    } else if (c == ',') {
      row.push_back(std::move(cell));
      cell.clear();
    } else if (c == '\n') {
      if (!cell.empty() && cell.back() == '\r') cell.pop_back();
      row.push_back(std::move(cell));
      ++line_;
      return true;
    } else {
      cell += static_cast<char>(c);
    }
  }
  if (quoted) {
    throw FileError(path_.string() + ":" + std::to_string(row_line_) + ": unterminated quote");
  }
  if (!any) return false;
  row.push_back(std::move(cell));
  return true;
}

bool CsvReader::next(std::vector<std::string>& row) {
  while (read_row(row)) {
    if (row.size() == 1 && row[0].empty()) continue;  // blank lines
    if (row.size() != columns_.size()) {
      throw FileError(path_.string() + ":" + std::to_string(row_line_) + ": " +
                      std::to_string(row.size()) + " cells, but the header has " +
                      std::to_string(columns_.size()) + " columns");
    }
    return true;
  }
  return false;
}

TextTable read_text_csv(const std::filesystem::path& path) {
  CsvReader reader(path);
  TextTable table{reader.columns(), {}};
  for (std::vector<std::string> row; reader.next(row);) table.rows.push_back(std::move(row));
  return table;
}

void write_csv_line(std::ostream& out, const std::vector<std::string>& cells) {
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) out << ',';
    write_cell(out, cells[i]);
  }
  out << '\n';
}

void write_text_csv(const std::filesystem::path& path, const TextTable& table) {
  write_file_atomically(path, [&](std::ostream& out) {
    write_csv_line(out, table.columns);
    for (const std::vector<std::string>& row : table.rows) {
      if (row.size() != table.columns.size())
        throw std::logic_error("text table row of the wrong length");
      write_csv_line(out, row);
    }
  });
}

}  // namespace gaitlab
