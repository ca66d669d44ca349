#include <gtest/gtest.h>

#include <filesystem>

#include "report/figures.hpp"
#include "report/result_tables.hpp"
#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

namespace fs = std::filesystem;
using test::read_text;
using test::TempDir;

const fs::path kFixtures = fs::path(GAITLAB_SOURCE_DIR) / "tests/report/fixtures";
const fs::path kGolden = fs::path(GAITLAB_SOURCE_DIR) / "tests/report/golden";

std::vector<fs::path> fixture_dirs() {
  return {kFixtures / "sweep",       kFixtures / "plan", kFixtures / "cobyla",
          kFixtures / "plan/replay", kFixtures / "bdf",  kFixtures / "paired",
          kFixtures / "reproduction"};
}

TEST(Report, TablesMatchTheirGoldenFilesInEveryFormat) {
  // The fixtures are real outputs (fixtures/README.md); the golden files are
  // these tables as reviewed when the format was set.
  const std::vector<Table> tables = tables_for(fixture_dirs());
  // sweep, optimizers, integrators, direct, inverse, paired, reproduction
  ASSERT_EQ(tables.size(), 7u);
  for (const Table& t : tables) {
    for (TableFormat f : {TableFormat::markdown, TableFormat::csv, TableFormat::latex}) {
      const fs::path golden = kGolden / ("table_" + t.id + "." + table_extension(f));
      ASSERT_TRUE(fs::exists(golden)) << golden;
      EXPECT_EQ(render(t, f), read_text(golden)) << golden;
    }
  }
}

TEST(Report, TablesSayTheirUnitsAndProvenance) {
  for (const Table& t : tables_for(fixture_dirs())) {
    EXPECT_FALSE(t.note.empty()) << t.id;
    EXPECT_NE(t.note.find("gaitlab 0.1.0 (fixture)"), std::string::npos) << t.id;
    for (const auto& row : t.rows) EXPECT_EQ(row.size(), t.header.size()) << t.id;
  }
}

TEST(Report, NumbersAreFormattedToTheirSignificance) {
  EXPECT_EQ(significant(1.23456), "1.235");
  EXPECT_EQ(significant(9457.1999), "9457");
  EXPECT_EQ(significant(0.000123456), "1.235e-04");
  EXPECT_EQ(significant(8.14e6), "8140000");
  EXPECT_EQ(significant(8.14e6 + 0.5), "8.140e+06");
  EXPECT_EQ(significant(42.0), "42");
  EXPECT_EQ(significant(std::nullopt), "");
  EXPECT_EQ(rate_with_interval(0.5, 0.2366, 0.7634), "0.50 [0.24, 0.76]");
}

TEST(Report, PlotWritesAScriptPerFigureAndGnuplotDrawsThem) {
  TempDir dir;
  std::vector<fs::path> dirs = fixture_dirs();
  dirs.erase(dirs.begin());  // the sweep: tabulated, not drawn (refused below)
  const std::vector<Figure> figures = write_figures(dirs, dir.path());
  // plan: Figures 2-4, the ground reaction and the animation; cobyla: the
  // same; two replays: two each; the paired study: bands and violations for
  // its direct arm, the inverse errors, and the errors per joint for each of
  // its two inverse arms; the reproduction: cost against fixed tf, tf and J
  // against the hip bound.
  EXPECT_EQ(figures.size(), 5u + 5u + 2u + 2u + 5u + 2u);
  for (const Figure& f : figures) {
    EXPECT_TRUE(fs::exists(f.script)) << f.id;
    EXPECT_GT(fs::file_size(f.script), 100u) << f.id;
  }
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not installed: scripts checked only";
  for (const Figure& f : figures) {
    ASSERT_TRUE(draw(f)) << f.id << ": " << read_text(dir / (f.id + ".log"));
    for (const fs::path& out : f.outputs) {
      EXPECT_TRUE(fs::exists(out)) << out;
      EXPECT_GT(fs::file_size(out), 1000u) << out;
    }
  }
}

TEST(Report, UnknownDirectoriesAreNamed) {
  TempDir dir;
  EXPECT_THROW(tables_for({dir.path()}), std::runtime_error);
  EXPECT_THROW(write_figures({dir.path()}, dir.path()), std::runtime_error);
  EXPECT_EQ(test::error_of([&] { write_figures({kFixtures / "sweep"}, dir.path()); }),
            (kFixtures / "sweep").string() + ": a speed sweep has no figures (gaitlab tables " +
                (kFixtures / "sweep").string() + " gives its table)");
  EXPECT_THROW(parse_table_format("html"), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab
