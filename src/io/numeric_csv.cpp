#include "io/numeric_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string_view>
#include <unordered_set>
#include <utility>

#include "io/atomic_file.hpp"
#include "io/content_hash.hpp"
#include "io/file_bytes.hpp"
#include "io/file_error.hpp"
#include "parallel/ordered_parallel_for.hpp"
#include "parallel/parallel_for.hpp"
#include "util/trim.hpp"

namespace gaitlab {
namespace {

// Below this many bytes the file is parsed on one thread: starting a second
// costs more than the half it would parse.
constexpr std::size_t kBytesPerParseThread = std::size_t{1} << 20;
// Rows formatted per task. The writer holds two blocks' text per thread
// ahead of the one it writes, so its memory does not grow with the file.
constexpr std::size_t kRowsPerBlock = 1024;
// The longest shortest form of a double, "-2.2250738585072014e-308", and
// the comma or newline after it.
constexpr std::size_t kCellChars = 25;

// The data rows of one slice of the file, parsed on their own. Line numbers
// are counted from the slice's first line (0) and offset once the earlier
// slices' line counts are known.
struct ParsedSlice {
  std::vector<double> cells;
  std::vector<std::size_t> lines;
  std::size_t line_count = 0;
  std::optional<std::pair<std::size_t, std::string>> error;  // line, message after "FILE:LINE: "
};

// Room for as many rows as text holds lines of its first one's length
// (counting the newlines would read it all once more).
std::size_t rows_estimate(std::string_view text) {
  return text.size() / (std::min(text.find('\n'), text.size()) + 1) + 1;
}

void parse_slice(std::string_view text, const std::vector<std::string>& columns,
                 std::size_t reserve_rows, ParsedSlice& out) {
  const std::size_t width = columns.size();
  out.cells.reserve(reserve_rows * width);
  out.lines.reserve(reserve_rows);
  std::size_t line = 0;
  for (std::size_t start = 0; start < text.size(); ++line) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view content = text.substr(start, end - start);
    start = end + 1;
    if (trim(content).empty()) continue;
    // A row of the wrong length is refused as such, before any of its cells.
    const auto wrong_length = [&] {
      const auto count =
          1 + static_cast<std::size_t>(std::count(content.begin(), content.end(), ','));
      if (count == width) return false;
      out.error = {line, std::to_string(count) + " cells, but the header has " +
                             std::to_string(width) + " columns"};
      return true;
    };
    std::size_t from = 0;
    for (std::size_t i = 0; i < width; ++i) {
      // A cell as the lab writes it: a number right up to its comma (or the
      // line's end, for the last), parsed in one pass. Anything else (spaces
      // around it, a wrong count, not a number) takes the path below.
      {
        double v = 0;
        const char* const cell = content.data() + from;
        const char* const line_end = content.data() + content.size();
        const auto [last, ec] = std::from_chars(cell, line_end, v);
        if (ec == std::errc() && last != cell && std::isfinite(v) &&
            (i + 1 < width ? last != line_end && *last == ',' : last == line_end)) {
          out.cells.push_back(v);
          from = static_cast<std::size_t>(last - content.data()) + 1;
          continue;
        }
      }
      const std::size_t comma = std::min(content.find(',', from), content.size());
      if (comma == content.size() && i + 1 < width) {
        wrong_length();
        return;
      }
      const std::string_view c = trim(content.substr(from, comma - from));
      from = comma + 1;
      double v = 0;
      const auto [last, ec] = std::from_chars(c.data(), c.data() + c.size(), v);
      if (ec != std::errc() || last != c.data() + c.size() || !std::isfinite(v) || c.empty()) {
        if (!wrong_length()) {
          out.error = {
              line, "column '" + columns[i] + "': '" + std::string(c) + "' is not a finite number"};
        }
        return;
      }
      out.cells.push_back(v);
    }
    if (from <= content.size()) {  // a comma after the last column's cell
      wrong_length();
      return;
    }
    out.lines.push_back(line);
  }
  out.line_count = line;
}

// Splits text into `count` slices of about equal size, each but the last
// ending just after a newline, so that no line is cut.
std::vector<std::string_view> line_slices(std::string_view text, std::size_t count) {
  std::vector<std::string_view> slices;
  std::size_t start = 0;
  for (std::size_t k = 1; k < count && start < text.size(); ++k) {
    const std::size_t target = std::max(start, text.size() * k / count);
    const std::size_t newline = text.find('\n', target);
    if (newline == std::string_view::npos) break;
    slices.push_back(text.substr(start, newline + 1 - start));
    start = newline + 1;
  }
  slices.push_back(text.substr(start));
  return slices;
}

}  // namespace

std::optional<std::size_t> NumericTable::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return i;
  }
  return std::nullopt;
}

void NumericTable::add_row(std::span<const double> values) {
  if (values.size() != columns.size()) {
    throw std::logic_error("NumericTable::add_row: " + std::to_string(values.size()) +
                           " cells for " + std::to_string(columns.size()) + " columns");
  }
  cells.insert(cells.end(), values.begin(), values.end());
}

NumericTable read_numeric_csv(const std::filesystem::path& path, unsigned threads) {
  const FileBytes bytes(path);
  const std::string_view text = bytes.view();
  const auto where = [&](std::size_t line) { return path.string() + ":" + std::to_string(line); };

  // The header: the first line that is not blank. A UTF-8 byte-order mark
  // (some spreadsheets write one) is no part of the first column's name.
  std::string_view rest = text;
  if (rest.starts_with("\xEF\xBB\xBF")) rest.remove_prefix(3);
  std::size_t header_line = 0;
  std::string_view header;
  while (!rest.empty() && trim(header).empty()) {
    ++header_line;
    const std::size_t end = std::min(rest.find('\n'), rest.size());
    header = rest.substr(0, end);
    rest.remove_prefix(std::min(end + 1, rest.size()));
  }
  if (trim(header).empty()) {
    throw FileError(path.string() + ": empty file, expected a header line");
  }
  NumericTable table;
  std::unordered_set<std::string> seen;  // the header's names, for duplicates
  for (std::size_t from = 0;;) {
    const std::size_t comma = std::min(header.find(',', from), header.size());
    const std::string_view c = trim(header.substr(from, comma - from));
    if (c.empty()) throw FileError(where(header_line) + ": empty column name in header");
    if (!seen.insert(std::string(c)).second) {
      throw FileError(where(header_line) + ": column '" + std::string(c) +
                      "' appears twice in the header");
    }
    table.columns.emplace_back(c);
    if (comma == header.size()) break;
    from = comma + 1;
  }

  const std::size_t wanted =
      std::min<std::size_t>(thread_count(threads), 1 + rest.size() / kBytesPerParseThread);
  const std::vector<std::string_view> slices = line_slices(rest, wanted);
  std::vector<ParsedSlice> parsed(slices.size());
  // The first slice's cells become the table's, with room for the rest.
  parallel_for(slices.size(), static_cast<unsigned>(slices.size()), [&](std::size_t k) {
    parse_slice(slices[k], table.columns, rows_estimate(k == 0 ? rest : slices[k]), parsed[k]);
  });

  // The first error in the file's order is the one a reader line by line
  // would meet; every slice before it parsed whole.
  std::size_t first_line = header_line + 1;
  for (ParsedSlice& slice : parsed) {
    if (slice.error)
      throw FileError(where(first_line + slice.error->first) + ": " + slice.error->second);
    if (table.cells.empty()) {
      table.cells = std::move(slice.cells);
    } else {
      table.cells.insert(table.cells.end(), slice.cells.begin(), slice.cells.end());
    }
    for (const std::size_t line : slice.lines) table.line_numbers.push_back(first_line + line);
    first_line += slice.line_count;
  }
  return table;
}

void write_numeric_csv(const std::filesystem::path& path, const NumericTable& table,
                       unsigned threads) {
  const std::size_t width = table.columns.size();
  if (width == 0 ? !table.cells.empty() : table.cells.size() % width != 0) {
    throw std::logic_error("write_numeric_csv: " + std::to_string(table.cells.size()) +
                           " cells do not fill rows of " + std::to_string(width) + " columns");
  }
  write_numeric_csv(
      path, table.columns, table.row_count(),
      [&](std::size_t r, std::span<double> cells) {
        std::copy_n(table.row(r).begin(), table.columns.size(), cells.begin());
      },
      threads);
}

void write_numeric_csv(const std::filesystem::path& path, const std::vector<std::string>& columns,
                       std::size_t rows, const RowSource& row, unsigned threads,
                       ContentHash* hash) {
  const std::size_t width = columns.size();
  const std::size_t blocks = (rows + kRowsPerBlock - 1) / kRowsPerBlock;
  const unsigned used = thread_count(threads);
  // One block's text, and where its first non-finite cell is (row, column).
  // The text has room for the longest form of every cell (a row of no
  // columns is its newline), so it is written in place, never grown.
  struct Block {
    std::unique_ptr<char[]> text;
    std::size_t size = 0;
    std::optional<std::pair<std::size_t, std::size_t>> bad;
    double bad_value = 0;
  };
  const auto format_block = [&](std::size_t b) {
    Block out;
    out.text = std::make_unique_for_overwrite<char[]>(kRowsPerBlock *
                                                      std::max<std::size_t>(width * kCellChars, 1));
    char* p = out.text.get();
    std::vector<double> cells(width);
    for (std::size_t r = b * kRowsPerBlock, end = std::min(rows, (b + 1) * kRowsPerBlock); r < end;
         ++r) {
      row(r, cells);
      for (std::size_t i = 0; i < width; ++i) {
        // The reader refuses non-finite cells, so the writer must not make them.
        if (!std::isfinite(cells[i])) {
          out.bad = {r, i};
          out.bad_value = cells[i];
          return out;
        }
        if (i) *p++ = ',';
        p = std::to_chars(p, p + kCellChars, cells[i]).ptr;
      }
      *p++ = '\n';
    }
    out.size = static_cast<std::size_t>(p - out.text.get());
    return out;
  };
  write_file_atomically(path, [&](std::ostream& out) {
    std::string header;
    for (std::size_t i = 0; i < width; ++i) header += (i ? "," : "") + columns[i];
    header += '\n';
    out << header;
    if (hash) hash->update(header);
    // Formatted on every thread, written in order: two blocks per thread
    // ahead at most.
    ordered_parallel_for(blocks, used, 2 * std::size_t{used}, format_block, [&](Block&& block) {
      // In order, so the error names the file's first non-finite cell.
      if (const auto& bad = block.bad) {
        throw std::runtime_error("cannot write " + path.string() + ": row " +
                                 std::to_string(bad->first + 1) + ", column '" +
                                 columns[bad->second] + "' is " + format_double(block.bad_value));
      }
      out.write(block.text.get(), static_cast<std::streamsize>(block.size));
      if (hash) hash->update({block.text.get(), block.size});
    });
  });
}

}  // namespace gaitlab
