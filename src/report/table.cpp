#include "report/table.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "util/named_values.hpp"

namespace gaitlab {

namespace {
constexpr Named<TableFormat> kFormats[] = {
    {TableFormat::markdown, "md"}, {TableFormat::csv, "csv"}, {TableFormat::latex, "tex"}};
}  // namespace

TableFormat parse_table_format(const std::string& name) {
  return parse_named(kFormats, name, "table format");
}
std::string table_extension(TableFormat f) { return name_of(kFormats, f); }

std::string significant(std::optional<double> v, int digits) {
  if (!v) return "";
  const double x = *v;
  if (!std::isfinite(x)) return std::isnan(x) ? "nan" : (x > 0 ? "inf" : "-inf");
  char buf[64];
  if (x == std::round(x) && std::abs(x) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", x);
    return buf;
  }
  const double a = std::abs(x);
  if (a >= 1e-3 && a < 1e6) {
    // Fixed notation with as many decimals as `digits` significant ones need.
    const int magnitude = static_cast<int>(std::floor(std::log10(a)));
    const int decimals = std::max(0, digits - 1 - magnitude);
    std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  } else {
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, x);
  }
  return buf;
}

std::string rate(std::optional<double> v) {
  if (!v) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", *v);
  return buf;
}

std::string rate_with_interval(std::optional<double> rate, std::optional<double> low,
                               std::optional<double> high) {
  if (!rate) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f [%.2f, %.2f]", *rate, low.value_or(0), high.value_or(1));
  return buf;
}

namespace {

std::string csv_cell(const std::string& c) {
  if (c.find_first_of(",\"\n") == std::string::npos) return c;
  std::string q = "\"";
  for (char ch : c) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string latex_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
      case '%':
      case '$':
      case '#':
      case '_':
      case '{':
      case '}':
        out += '\\';
        out += c;
        break;
      case '^':
        out += "\\^{}";
        break;
      case '>':
        out += "$>$";
        break;
      case '<':
        out += "$<$";
        break;
      case '~':
        out += "\\~{}";
        break;
      case '\\':
        out += "\\textbackslash{}";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

std::string render(const Table& t, TableFormat format) {
  std::ostringstream out;
  switch (format) {
    case TableFormat::markdown: {
      out << "**" << t.title << "**\n\n|";
      for (const std::string& h : t.header) out << ' ' << h << " |";
      out << "\n|";
      for (std::size_t i = 0; i < t.header.size(); ++i) out << (i == 0 ? "---|" : "---:|");
      out << '\n';
      for (const auto& row : t.rows) {
        out << '|';
        for (const std::string& c : row) out << ' ' << c << " |";
        out << '\n';
      }
      if (!t.note.empty()) out << '\n' << t.note << '\n';
      break;
    }
    case TableFormat::csv: {
      for (std::size_t i = 0; i < t.header.size(); ++i)
        out << (i ? "," : "") << csv_cell(t.header[i]);
      out << '\n';
      for (const auto& row : t.rows) {
        for (std::size_t i = 0; i < row.size(); ++i) out << (i ? "," : "") << csv_cell(row[i]);
        out << '\n';
      }
      break;
    }
    case TableFormat::latex: {
      out << "% " << t.note << "\n\\begin{table}\n\\centering\n\\caption{" << latex_escape(t.title)
          << "}\n\\label{tab:" << t.id << "}\n\\begin{tabular}{l";
      for (std::size_t i = 1; i < t.header.size(); ++i) out << 'r';
      out << "}\n\\toprule\n";
      for (std::size_t i = 0; i < t.header.size(); ++i)
        out << (i ? " & " : "") << latex_escape(t.header[i]);
      out << " \\\\\n\\midrule\n";
      for (const auto& row : t.rows) {
        for (std::size_t i = 0; i < row.size(); ++i)
          out << (i ? " & " : "") << latex_escape(row[i]);
        out << " \\\\\n";
      }
      out << "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
      break;
    }
  }
  return out.str();
}

}  // namespace gaitlab
