#include "io/numeric_csv.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

using test::error_of;
using test::TempDir;
using test::write_text;

TEST(NumericCsv, RoundTripsEveryDoubleBitForBit) {
  // The spec asks for full precision; shortest round-trip text must give
  // back the identical bits, including extremes and subnormals.
  TempDir dir;
  std::mt19937_64 rng(31);
  std::uniform_int_distribution<std::uint64_t> bits;
  NumericTable table{{"a", "b", "c"}, {}, {}};
  table.add_row({std::numeric_limits<double>::min(), std::numeric_limits<double>::max(),
                 std::numeric_limits<double>::denorm_min()});
  table.add_row({-0.0, 0.1, 1.0 / 3.0});
  while (table.row_count() < 200) {
    std::vector<double> row;
    while (row.size() < 3) {
      const std::uint64_t b = bits(rng);
      double v;
      std::memcpy(&v, &b, sizeof v);
      if (std::isfinite(v)) row.push_back(v);
    }
    table.add_row(row);
  }
  write_numeric_csv(dir / "t.csv", table);
  const NumericTable back = read_numeric_csv(dir / "t.csv");
  ASSERT_EQ(back.columns, table.columns);
  ASSERT_EQ(back.row_count(), table.row_count());
  for (std::size_t r = 0; r < table.row_count(); ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_EQ(std::memcmp(&back.row(r)[c], &table.row(r)[c], sizeof(double)), 0)
          << "row " << r << " col " << c << ": " << format_double(table.row(r)[c]);
    }
  }
}

TEST(NumericCsv, AcceptsCrlfBlankLinesAndSpaces) {
  TempDir dir;
  write_text(dir / "t.csv", "x, y\r\n\r\n1, 2\r\n 3 ,4\r\n\n");
  const NumericTable t = read_numeric_csv(dir / "t.csv");
  ASSERT_EQ(t.row_count(), 2u);
  EXPECT_EQ(t.columns[1], "y");
  EXPECT_EQ(t.row(1)[0], 3.0);
  EXPECT_EQ(t.line_numbers[1], 4u);
}

TEST(NumericCsv, RefusesANonNumberWithItsLineAndColumn) {
  TempDir dir;
  write_text(dir / "t.csv", "x,y\n1,2\n3,abc\n");
  EXPECT_EQ(error_of([&] { read_numeric_csv(dir / "t.csv"); }),
            (dir / "t.csv").string() + ":3: column 'y': 'abc' is not a finite number");
}

TEST(NumericCsv, RefusesNanInfAndEmptyCells) {
  TempDir dir;
  for (const char* cell : {"nan", "inf", "-inf", "", "1.5x", "0x10"}) {
    write_text(dir / "t.csv", std::string("x,y\n1,") + cell + "\n");
    EXPECT_NE(error_of([&] { read_numeric_csv(dir / "t.csv"); }).find(":2: column 'y'"),
              std::string::npos)
        << "cell '" << cell << "'";
  }
}

TEST(NumericCsv, RefusesARowOfTheWrongLength) {
  TempDir dir;
  write_text(dir / "t.csv", "x,y\n1,2,3\n");
  EXPECT_EQ(error_of([&] { read_numeric_csv(dir / "t.csv"); }),
            (dir / "t.csv").string() + ":2: 3 cells, but the header has 2 columns");
}

TEST(NumericCsv, RefusesAnEmptyFileAndRepeatedColumns) {
  TempDir dir;
  write_text(dir / "empty.csv", "\n\n");
  EXPECT_EQ(error_of([&] { read_numeric_csv(dir / "empty.csv"); }),
            (dir / "empty.csv").string() + ": empty file, expected a header line");
  write_text(dir / "twice.csv", "x,x\n1,2\n");
  EXPECT_EQ(error_of([&] { read_numeric_csv(dir / "twice.csv"); }),
            (dir / "twice.csv").string() + ":1: column 'x' appears twice in the header");
  EXPECT_EQ(error_of([&] { read_numeric_csv(dir / "missing.csv"); }),
            (dir / "missing.csv").string() + ": cannot open for reading");
}

TEST(NumericCsv, WriterRefusesNonFiniteCells) {
  TempDir dir;
  NumericTable t{{"x"}, {std::numeric_limits<double>::quiet_NaN()}, {}};
  EXPECT_NE(error_of([&] { write_numeric_csv(dir / "t.csv", t); }).find("row 1, column 'x'"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "t.csv"));
}

TEST(NumericCsv, RefusesAShortRowAsShortBeforeItsCells) {
  TempDir dir;
  write_text(dir / "t.csv", "x,y\n1\n");
  EXPECT_EQ(error_of([&] { read_numeric_csv(dir / "t.csv"); }),
            (dir / "t.csv").string() + ":2: 1 cells, but the header has 2 columns");
  // A row that is both short and not a number is refused for its length,
  // as the reader did when it counted the cells first.
  write_text(dir / "t.csv", "x,y\nabc\n");
  EXPECT_EQ(error_of([&] { read_numeric_csv(dir / "t.csv"); }),
            (dir / "t.csv").string() + ":2: 1 cells, but the header has 2 columns");
  write_text(dir / "t.csv", "x,y\n1,abc,3\n");
  EXPECT_EQ(error_of([&] { read_numeric_csv(dir / "t.csv"); }),
            (dir / "t.csv").string() + ":2: 3 cells, but the header has 2 columns");
}

// A file of `rows` rows of three columns, over a few MB so that the reader
// splits it across threads (it takes a thread per MB), with the forms a
// hand-edited file may hold: blank lines, CRLF, spaces around cells.
std::string varied_csv(std::size_t rows) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> value(-1e3, 1e3);
  std::string text = "a, b ,c\n";
  for (std::size_t r = 0; r < rows; ++r) {
    const std::string cells[3] = {format_double(value(rng)), format_double(value(rng)),
                                  format_double(r * 0.001)};
    switch (r % 7) {
      case 0:
        text += cells[0] + ", " + cells[1] + " ," + cells[2] + "\r\n";
        break;
      case 1:
        text += cells[0] + "," + cells[1] + "," + cells[2] + "\n\n";
        break;
      case 2:
        text += " " + cells[0] + "," + cells[1] + ",\t" + cells[2] + " \n";
        break;
      default:
        text += cells[0] + "," + cells[1] + "," + cells[2] + "\n";
    }
  }
  return text;
}

TEST(NumericCsv, ReadsTheSameOnEveryThreadCount) {
  TempDir dir;
  const std::size_t rows = 60000;  // ~3.5 MB: up to 4 slices
  write_text(dir / "t.csv", varied_csv(rows));
  const NumericTable one = read_numeric_csv(dir / "t.csv", 1);
  ASSERT_EQ(one.row_count(), rows);
  ASSERT_EQ(one.columns, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(one.line_numbers[1], 3u);  // the row after a CRLF row
  EXPECT_EQ(one.line_numbers[2], 5u);  // after a blank line
  for (unsigned threads : {2u, 3u, 4u, 7u, 0u}) {
    const NumericTable many = read_numeric_csv(dir / "t.csv", threads);
    EXPECT_EQ(many.columns, one.columns) << threads;
    EXPECT_EQ(many.line_numbers, one.line_numbers) << threads;
    ASSERT_EQ(many.cells.size(), one.cells.size()) << threads;
    EXPECT_EQ(std::memcmp(many.cells.data(), one.cells.data(), one.cells.size() * sizeof(double)),
              0)
        << threads;
  }
}

TEST(NumericCsv, NamesTheFirstBadLineOnEveryThreadCount) {
  TempDir dir;
  std::string text = varied_csv(60000);
  // Two faults, each in a different quarter: the earlier is the one named.
  const auto line_start = [&](std::size_t at) { return text.find('\n', at) + 1; };
  const std::size_t late = line_start(text.size() * 7 / 8);
  text.insert(late, "1,2\n");
  const std::size_t early = line_start(text.size() * 5 / 8);
  text.insert(early, "1,oops,3\n");
  write_text(dir / "t.csv", text);
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(
                                   text.begin(), text.begin() + static_cast<long>(early), '\n'));
  const std::string expected = (dir / "t.csv").string() + ":" + std::to_string(line) +
                               ": column 'b': 'oops' is not a finite number";
  for (unsigned threads : {1u, 2u, 3u, 4u, 7u}) {
    EXPECT_EQ(error_of([&] { read_numeric_csv(dir / "t.csv", threads); }), expected) << threads;
  }
  // With only the late fault, its line number counts every slice before it.
  text.erase(early, std::string("1,oops,3\n").size());
  write_text(dir / "t.csv", text);
  const std::size_t late_line =
      1 + static_cast<std::size_t>(
              std::count(text.begin(), text.begin() + static_cast<long>(late), '\n'));
  for (unsigned threads : {1u, 2u, 4u}) {
    EXPECT_EQ(error_of([&] { read_numeric_csv(dir / "t.csv", threads); }),
              (dir / "t.csv").string() + ":" + std::to_string(late_line) +
                  ": 2 cells, but the header has 3 columns")
        << threads;
  }
}

TEST(NumericCsv, WritesTheSameBytesOnEveryThreadCount) {
  TempDir dir;
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::uint64_t> bits;
  NumericTable table{{"a", "b", "c", "d"}, {}, {}};
  while (table.cells.size() < 4 * 5000) {  // 5 blocks of the writer's 1,024 rows
    const std::uint64_t b = bits(rng);
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (std::isfinite(v)) table.cells.push_back(v);
  }
  write_numeric_csv(dir / "one.csv", table, 1);
  const std::string one = test::read_text(dir / "one.csv");
  for (unsigned threads : {2u, 3u, 8u, 0u}) {
    write_numeric_csv(dir / "many.csv", table, threads);
    EXPECT_EQ(test::read_text(dir / "many.csv"), one) << threads;
  }
  const NumericTable back = read_numeric_csv(dir / "one.csv");
  ASSERT_EQ(back.cells.size(), table.cells.size());
  EXPECT_EQ(std::memcmp(back.cells.data(), table.cells.data(), table.cells.size() * sizeof(double)),
            0);
}

TEST(NumericCsv, WriterNamesTheFirstNonFiniteCellAcrossBlocks) {
  TempDir dir;
  NumericTable table{{"a", "b"}, std::vector<double>(2 * 5000, 1.0), {}};
  table.row(4000)[1] = std::numeric_limits<double>::quiet_NaN();
  table.row(4500)[0] = std::numeric_limits<double>::infinity();
  table.row(1500)[0] = -std::numeric_limits<double>::infinity();
  for (unsigned threads : {1u, 2u, 3u, 5u}) {
    EXPECT_EQ(error_of([&] { write_numeric_csv(dir / "t.csv", table, threads); }),
              "cannot write " + (dir / "t.csv").string() + ": row 1501, column 'a' is -inf")
        << threads;
    EXPECT_FALSE(std::filesystem::exists(dir / "t.csv"));
  }
}

TEST(NumericCsv, AFailingRowSourceStopsEveryWriterAndLeavesNoFile) {
  // Blocks wait for the one before them to be written: a failure in one
  // must release them, not hang the write.
  TempDir dir;
  for (unsigned threads : {1u, 2u, 4u}) {
    EXPECT_EQ(error_of([&] {
                write_numeric_csv(
                    dir / "t.csv", {"a"}, 10000,
                    [](std::size_t r, std::span<double> c) {
                      if (r == 3000) throw std::runtime_error("row source failed at 3000");
                      c[0] = static_cast<double>(r);
                    },
                    threads);
              }),
              "row source failed at 3000")
        << threads;
    EXPECT_FALSE(std::filesystem::exists(dir / "t.csv"));
  }
  write_numeric_csv(dir / "t.csv", {"a"}, 3, [](std::size_t r, std::span<double> c) { c[0] = r; });
  EXPECT_EQ(test::read_text(dir / "t.csv"), "a\n0\n1\n2\n");
}

TEST(NumericCsv, AddRowRefusesAWrongLength) {
  NumericTable table{{"a", "b"}, {}, {}};
  table.add_row({1.0, 2.0});
  EXPECT_THROW(table.add_row({1.0}), std::logic_error);
  ASSERT_EQ(table.row_count(), 1u);
  EXPECT_EQ(table.row(0)[1], 2.0);
}

}  // namespace
}  // namespace gaitlab
