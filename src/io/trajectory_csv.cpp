#include "io/trajectory_csv.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "io/file_error.hpp"
#include "io/numeric_csv.hpp"

namespace gaitlab {
namespace {

std::vector<std::string> names_for(const std::string& prefix) {
  std::vector<std::string> names;
  for (int n : kLinkNumber) names.push_back(prefix + std::to_string(n));
  return names;
}

// Column positions of the schema's fields in a file read by name.
struct ColumnMap {
  std::size_t t;
  std::array<std::size_t, 5> q, qd, qdd, torque;
};

std::size_t require_column(const NumericTable& table, const std::filesystem::path& path,
                           const std::string& name) {
  if (const auto i = table.column_index(name)) return *i;
  throw FileError(path.string() + ":1: missing column '" + name + "'");
}

std::array<std::size_t, 5> require_columns(const NumericTable& table,
                                           const std::filesystem::path& path,
                                           const std::string& prefix) {
  std::array<std::size_t, 5> index{};
  const std::vector<std::string> names = names_for(prefix);
  for (std::size_t j = 0; j < 5; ++j) index[j] = require_column(table, path, names[j]);
  return index;
}

Vector5 gather(std::span<const double> row, const std::array<std::size_t, 5>& index) {
  Vector5 v;
  for (std::size_t j = 0; j < 5; ++j) v(static_cast<Eigen::Index>(j)) = row[index[j]];
  return v;
}

enum class Columns { kinematics, trajectory, torques, angles };

// The range of each schema column a reader accepts (issue 35, D5 and D7;
// docs/reliability.md, "Limits"): a thousand times beyond what a body does
// (a sprinter's joints turn at ~50 rad/s and accelerate at ~1e4 rad/s^2,
// and their moments are ~1e3 N m), and small enough that every product
// the dynamics, the differentiators and the splines form (qd^2 times
// inertias, sums of squares over 10^7 samples) stays far inside the
// doubles. A value beyond is the file's error, named by line and column.
struct ColumnRange {
  const char* prefix;
  double bound;
  const char* unit;
};
constexpr ColumnRange kTimeRange{"t", 1e6, "s"};
constexpr ColumnRange kRanges[] = {
    {"th", 1e3, "rad"}, {"thd", 1e5, "rad/s"}, {"thdd", 1e7, "rad/s^2"}, {"T", 1e7, "N m"}};

void check_range(const NumericTable& table, const std::filesystem::path& path, std::size_t column,
                 const ColumnRange& range) {
  for (std::size_t r = 0; r < table.row_count(); ++r) {
    const double v = table.row(r)[column];
    if (std::abs(v) <= range.bound) continue;
    throw FileError(path.string() + ":" + std::to_string(table.line_numbers[r]) + ": column '" +
                    table.columns[column] + "' = " + format_double(v) + " lies outside +-" +
                    format_double(range.bound) + " " + range.unit +
                    " (docs/reliability.md, \"Limits\")");
  }
}

// Reads the table and checks what every file needs: the columns asked for,
// at least one row, strictly increasing time.
NumericTable read_checked(const std::filesystem::path& path, ColumnMap& map, Columns columns,
                          unsigned threads) {
  NumericTable table = read_numeric_csv(path, threads);
  // A walking plan (a `step` column) holds each step in its own stance
  // frame, with the angles jumping at every support exchange: tools that
  // integrate or differentiate take its first step, which starts at rest.
  if (const auto step = table.column_index("step")) {
    std::size_t kept = 0;
    for (std::size_t r = 0; r < table.row_count(); ++r) {
      if (table.row(r)[*step] != 0) continue;
      if (kept != r)
        std::copy_n(table.row(r).begin(), table.columns.size(), table.row(kept).begin());
      table.line_numbers[kept++] = table.line_numbers[r];
    }
    table.cells.resize(kept * table.columns.size());
    table.line_numbers.resize(kept);
  }
  map.t = require_column(table, path, "t");
  if (columns != Columns::torques) map.q = require_columns(table, path, "th");
  if (columns == Columns::kinematics || columns == Columns::trajectory) {
    map.qd = require_columns(table, path, "thd");
    map.qdd = require_columns(table, path, "thdd");
  }
  if (columns == Columns::trajectory || columns == Columns::torques) {
    map.torque = require_columns(table, path, "T");
  }
  if (table.row_count() == 0) throw FileError(path.string() + ": no data rows");
  check_range(table, path, map.t, kTimeRange);
  const auto check_group = [&](bool read, const std::array<std::size_t, 5>& index,
                               const ColumnRange& range) {
    if (!read) return;
    for (std::size_t j : index) check_range(table, path, j, range);
  };
  check_group(columns != Columns::torques, map.q, kRanges[0]);
  check_group(columns == Columns::kinematics || columns == Columns::trajectory, map.qd, kRanges[1]);
  check_group(columns == Columns::kinematics || columns == Columns::trajectory, map.qdd,
              kRanges[2]);
  check_group(columns == Columns::trajectory || columns == Columns::torques, map.torque,
              kRanges[3]);
  for (std::size_t r = 1; r < table.row_count(); ++r) {
    const double previous = table.row(r - 1)[map.t];
    const double current = table.row(r)[map.t];
    if (!(current > previous)) {
      throw FileError(path.string() + ":" + std::to_string(table.line_numbers[r]) +
                      ": t = " + format_double(current) +
                      " does not increase (previous row: t = " + format_double(previous) + ")");
    }
  }
  return table;
}

KinematicSample kinematic_sample(std::span<const double> row, const ColumnMap& map) {
  return {row[map.t], gather(row, map.q), gather(row, map.qd), gather(row, map.qdd)};
}

void append_kinematics(std::vector<double>& cells, const KinematicSample& s) {
  cells.push_back(s.t);
  for (const Vector5* v : {&s.q, &s.qd, &s.qdd}) cells.insert(cells.end(), v->begin(), v->end());
}

}  // namespace

const std::vector<std::string>& kinematics_column_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n{"t"};
    for (const char* prefix : {"th", "thd", "thdd"}) {
      const std::vector<std::string> group = names_for(prefix);
      n.insert(n.end(), group.begin(), group.end());
    }
    return n;
  }();
  return names;
}

const std::vector<std::string>& trajectory_column_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = kinematics_column_names();
    const std::vector<std::string> torques = names_for("T");
    n.insert(n.end(), torques.begin(), torques.end());
    return n;
  }();
  return names;
}

Kinematics read_kinematics_csv(const std::filesystem::path& path, unsigned threads) {
  ColumnMap map{};
  const NumericTable table = read_checked(path, map, Columns::kinematics, threads);
  Kinematics out;
  out.reserve(table.row_count());
  for (const std::span<const double> row : table.rows()) out.push_back(kinematic_sample(row, map));
  return out;
}

Trajectory read_trajectory_csv(const std::filesystem::path& path, unsigned threads) {
  ColumnMap map{};
  const NumericTable table = read_checked(path, map, Columns::trajectory, threads);
  Trajectory out;
  out.reserve(table.row_count());
  for (const std::span<const double> row : table.rows()) {
    out.push_back({kinematic_sample(row, map), gather(row, map.torque)});
  }
  return out;
}

AngleTable read_angles_csv(const std::filesystem::path& path, unsigned threads) {
  ColumnMap map{};
  const NumericTable table = read_checked(path, map, Columns::angles, threads);
  AngleTable out;
  out.t.reserve(table.row_count());
  out.q.reserve(table.row_count());
  for (const std::span<const double> row : table.rows()) {
    out.t.push_back(row[map.t]);
    out.q.push_back(gather(row, map.q));
  }
  return out;
}

TorqueTable read_torque_csv(const std::filesystem::path& path) {
  ColumnMap map{};
  const NumericTable table = read_checked(path, map, Columns::torques, 1);
  TorqueTable out;
  for (const std::span<const double> row : table.rows()) {
    out.t.push_back(row[map.t]);
    out.torque.push_back(gather(row, map.torque));
  }
  return out;
}

void write_kinematics_csv(const std::filesystem::path& path, const Kinematics& kinematics,
                          unsigned threads) {
  NumericTable table{kinematics_column_names(), {}, {}};
  table.cells.reserve(kinematics.size() * table.columns.size());
  for (const KinematicSample& s : kinematics) append_kinematics(table.cells, s);
  write_numeric_csv(path, table, threads);
}

void write_trajectory_csv(const std::filesystem::path& path, const Trajectory& trajectory,
                          const std::vector<ExtraColumn>& extras, unsigned threads,
                          ContentHash* hash) {
  std::vector<std::string> columns = trajectory_column_names();
  for (const ExtraColumn& e : extras) {
    if (std::find(columns.begin(), columns.end(), e.name) != columns.end()) {
      throw std::logic_error("extra column '" + e.name + "' repeats a column name");
    }
    if (e.values.size() != trajectory.size()) {
      throw std::logic_error("extra column '" + e.name + "' has " +
                             std::to_string(e.values.size()) + " values for " +
                             std::to_string(trajectory.size()) + " samples");
    }
    columns.push_back(e.name);
  }
  // Each row gathered as it is written: a 48,000-row trajectory is not
  // copied into a table first.
  write_numeric_csv(
      path, columns, trajectory.size(),
      [&](std::size_t i, std::span<double> cells) {
        const TrajectorySample& s = trajectory[i];
        auto at = cells.begin();
        *at++ = s.t;
        for (const Vector5* v : {&s.q, &s.qd, &s.qdd, &s.torque})
          at = std::copy(v->begin(), v->end(), at);
        for (const ExtraColumn& e : extras) *at++ = e.values[i];
      },
      threads, hash);
}

std::vector<ExtraColumn> gait_extra_columns(const FiveLinkModel& model,
                                            const Trajectory& trajectory, unsigned threads) {
  GaitColumns gait = gait_columns(model, trajectory, threads);
  return {{"X1", std::move(gait.X1)},
          {"X2", std::move(gait.X2)},
          {"Y1", std::move(gait.Y1)},
          {"Ytoe", std::move(gait.toe_height)},
          {"Fx0", std::move(gait.ground_force_x)},
          {"Fy0", std::move(gait.ground_force_y)},
          {"CoP0", std::move(gait.centre_of_pressure)}};
}

}  // namespace gaitlab
