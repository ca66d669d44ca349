#include "io/numeric_csv.hpp"

#include <gtest/gtest.h>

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
  table.rows.push_back({std::numeric_limits<double>::min(), std::numeric_limits<double>::max(),
                        std::numeric_limits<double>::denorm_min()});
  table.rows.push_back({-0.0, 0.1, 1.0 / 3.0});
  while (table.rows.size() < 200) {
    std::vector<double> row;
    while (row.size() < 3) {
      const std::uint64_t b = bits(rng);
      double v;
      std::memcpy(&v, &b, sizeof v);
      if (std::isfinite(v)) row.push_back(v);
    }
    table.rows.push_back(row);
  }
  write_numeric_csv(dir / "t.csv", table);
  const NumericTable back = read_numeric_csv(dir / "t.csv");
  ASSERT_EQ(back.columns, table.columns);
  ASSERT_EQ(back.rows.size(), table.rows.size());
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      EXPECT_EQ(std::memcmp(&back.rows[r][c], &table.rows[r][c], sizeof(double)), 0)
          << "row " << r << " col " << c << ": " << format_double(table.rows[r][c]);
    }
  }
}

TEST(NumericCsv, AcceptsCrlfBlankLinesAndSpaces) {
  TempDir dir;
  write_text(dir / "t.csv", "x, y\r\n\r\n1, 2\r\n 3 ,4\r\n\n");
  const NumericTable t = read_numeric_csv(dir / "t.csv");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.columns[1], "y");
  EXPECT_EQ(t.rows[1][0], 3.0);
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
  NumericTable t{{"x"}, {{std::numeric_limits<double>::quiet_NaN()}}, {}};
  EXPECT_NE(error_of([&] { write_numeric_csv(dir / "t.csv", t); }).find("row 1, column 'x'"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "t.csv"));
}

}  // namespace
}  // namespace gaitlab
