#include "results/summary_csv.hpp"

#include "results/study_cells.hpp"
#include "util/format_double.hpp"

namespace gaitlab {

StudyTable summary_table(const std::vector<SummaryRow>& rows) {
  using enum ColumnKind;
  StudyTable out{
      {{"arm", "side", "level", "metric", "n", "mean", "median", "p95", "rate", "rate_low",
        "rate_high"},
       {}},
      {text, text, number, text, integer, number, number, number, number, number, number}};
  for (const SummaryRow& r : rows) {
    out.table.rows.push_back({r.arm, study_side_name(r.side), format_double(r.level), r.metric,
                              std::to_string(r.n), cell(r.mean), cell(r.median), cell(r.p95),
                              cell(r.rate), cell(r.rate_low), cell(r.rate_high)});
  }
  return out;
}

void write_summary_csv(const std::filesystem::path& path, const std::vector<SummaryRow>& rows) {
  write_text_csv(path, summary_table(rows).table);
}

}  // namespace gaitlab
