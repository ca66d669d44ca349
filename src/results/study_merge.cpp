#include "results/study_merge.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <memory>
#include <queue>
#include <stdexcept>
#include <string>

#include "io/file_error.hpp"
#include "io/json_file.hpp"
#include "io/text_csv.hpp"
#include "results/study_cells.hpp"
#include "results/study_json.hpp"
#include "results/summary_csv.hpp"
#include "results/trials_csv.hpp"
#include "util/format_double.hpp"

namespace gaitlab {

namespace {

// The plan's content hash in a part's record (the plan, not its path: the
// same plan by two paths is one plan; a plan re-optimised in place is not).
std::string plan_hash(const ResultRecord& r) {
  for (const InputFile& f : r.inputs) {
    if (f.role == "plan") return f.sha1;
  }
  return "";
}

}  // namespace

namespace {

// One part as merge reads it: its study.json, its record and shard, and
// its trials.csv and deviation_curves.csv read one trial ahead.
struct StudyPart {
  std::filesystem::path dir;
  Json result;
  ResultRecord record;
  Shard shard;
  std::unique_ptr<CsvReader> trials, curves;
  bool feedback = false;
  std::size_t rows = 0, curve_rows = 0;  // data rows read
  std::optional<CurveRow> curve;         // the next curve row, if any
  std::optional<TrialRecord> head;       // the next trial, its curve filled
  std::size_t head_index = 0;            // its global index in the study
};

StudyPart read_study_part(const std::filesystem::path& dir) {
  StudyPart p;
  p.dir = dir;
  const std::filesystem::path json = dir / "study.json";
  named_with_file(json, [&] {
    p.result = read_json_file(json);
    p.record = read_record(p.result, json.string());
    const std::string shard = p.record.settings.at("run").at("shard").get<std::string>();
    try {
      p.shard = parse_shard(shard);
    } catch (const std::invalid_argument&) {
      throw FileError(json.string() + ": record.settings.run.shard '" + shard + "' is not I/N");
    }
    p.result.at("run").at("wall_time_s").get<double>();
  });
  return p;
}

// The next curve row of the part, if any.
void next_curve(StudyPart& p) {
  std::vector<std::string> cells;
  p.curve.reset();
  if (p.curves->next(cells)) {
    p.curve =
        curve_from_row(cells, p.curves->columns(), p.dir / "deviation_curves.csv", ++p.curve_rows);
  }
}

void open_part_files(StudyPart& p) {
  const std::filesystem::path trials = p.dir / "trials.csv",
                              curves = p.dir / "deviation_curves.csv";
  // 4 KiB buffers: two readers per part, a thousand parts in ~8 MB.
  constexpr std::size_t kBuffer = 4096;
  p.trials = std::make_unique<CsvReader>(trials, kBuffer);
  p.feedback = trial_file_feedback(p.trials->columns(), trials);
  p.curves = std::make_unique<CsvReader>(curves, kBuffer);
  check_curve_columns(p.curves->columns(), curves);
  next_curve(p);
}

// The part's next trial into head (none at the end), checked: one of the
// study's and of the part's shard (a known arm on its side, a level index
// and trial in range whose level is the study's, a global index the shard
// runs), after the one before it in the study's order; its curve the next
// curve row when that row is the trial's.
void advance(StudyPart& part, const StudyDefinition& study) {
  const std::filesystem::path file = part.dir / "trials.csv";
  std::vector<std::string> cells;
  if (!part.trials->next(cells)) {
    part.head.reset();
    if (part.curve) {
      throw FileError((part.dir / "deviation_curves.csv").string() + ": data row " +
                      std::to_string(part.curve_rows) +
                      ": a curve of no trial in trials.csv, or out of its order");
    }
    return;
  }
  ++part.rows;
  TrialRecord t = trial_from_row(cells, part.trials->columns(), file, part.rows);
  const auto where = [&] {
    return file.string() + ": data row " + std::to_string(part.rows) + ": ";
  };
  const std::size_t per_arm = study.levels.size() * static_cast<std::size_t>(study.trials);
  std::size_t arm = 0;
  while (arm < study.arms.size() && study.arms[arm].name != t.arm) ++arm;
  if (arm == study.arms.size() || study.arms[arm].side != t.side) {
    throw FileError(where() + "arm '" + one_line(t.arm) + "' (" + study_side_name(t.side) +
                    ") is not one of the study's");
  }
  if (static_cast<std::size_t>(t.level_index) >= study.levels.size() ||
      t.level != study.levels[static_cast<std::size_t>(t.level_index)]) {
    throw FileError(where() + "level_index " + std::to_string(t.level_index) + " (level " +
                    format_double(t.level) + ") is not one of the study's " +
                    std::to_string(study.levels.size()) + " levels");
  }
  if (t.trial >= study.trials) {
    throw FileError(where() + "trial " + std::to_string(t.trial) + " is beyond the study's " +
                    std::to_string(study.trials) + " trials per level");
  }
  const std::size_t global = arm * per_arm +
                             static_cast<std::size_t>(t.level_index) * study.trials +
                             static_cast<std::size_t>(t.trial);
  if (global % part.shard.count != static_cast<std::size_t>(part.shard.index)) {
    throw FileError(where() + "a trial of another shard than the part's " +
                    std::to_string(part.shard.index) + "/" + std::to_string(part.shard.count));
  }
  if (part.rows > 1 && global <= part.head_index) {  // head_index: the row above
    throw FileError(where() + "trial " + std::to_string(t.trial) + " of arm " + t.arm + ", level " +
                    format_double(t.level) +
                    (global == part.head_index ? " appears twice"
                                               : " comes before the row above it in the "
                                                 "study's order (arm, level, trial)"));
  }
  const std::optional<CurveRow>& curve = part.curve;
  if (t.side == StudySide::direct && curve && curve->arm == t.arm &&
      curve->level_index == t.level_index && curve->trial == t.trial) {
    t.deviation_curve = std::move(part.curve->values);
    next_curve(part);
  }
  part.head = std::move(t);
  part.head_index = global;
}

// A merge holds two open files per part: the soft limit raised to the hard
// one when that is needed, a clear error when even that is too few.
void ensure_open_files(std::size_t parts) {
  const rlim_t needed = 2 * static_cast<rlim_t>(parts) + 64;
  rlimit limit{};
  if (::getrlimit(RLIMIT_NOFILE, &limit) != 0 || limit.rlim_cur >= needed) return;
  if (limit.rlim_max != RLIM_INFINITY && limit.rlim_max < needed) {
    throw FileError("merge: " + std::to_string(parts) + " parts need " + std::to_string(needed) +
                    " open files, more than this system allows (" + std::to_string(limit.rlim_max) +
                    ", ulimit -Hn): merge fewer parts");
  }
  limit.rlim_cur = needed;
  ::setrlimit(RLIMIT_NOFILE, &limit);
}

// The parts are the shards 0 .. N-1 of one N, each once: a duplicate or a
// different N is an error; a missing shard is one unless allowed.
std::vector<int> check_shards(const std::vector<StudyPart>& parts, bool allow_incomplete) {
  const int count = parts.front().shard.count;
  std::vector<const StudyPart*> seen(static_cast<std::size_t>(count), nullptr);
  for (const StudyPart& p : parts) {
    const std::string shard = std::to_string(p.shard.index) + "/" + std::to_string(p.shard.count);
    if (p.shard.count != count) {
      throw FileError((p.dir / "study.json").string() + ": shard " + shard + ", but " +
                      (parts.front().dir / "study.json").string() + " is of " +
                      std::to_string(count) + " shards");
    }
    const StudyPart*& slot = seen[static_cast<std::size_t>(p.shard.index)];
    if (slot) {
      throw FileError((p.dir / "study.json").string() + ": shard " + shard + " again (also " +
                      slot->dir.string() + ")");
    }
    slot = &p;
  }
  std::vector<int> missing;
  for (int i = 0; i < count; ++i) {
    if (!seen[static_cast<std::size_t>(i)]) missing.push_back(i);
  }
  if (!missing.empty() && !allow_incomplete) {
    std::string list;
    for (int i : missing)
      list += (list.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(count);
    throw FileError("merge: shard(s) " + list + " missing (merge all " + std::to_string(count) +
                    " parts, or pass --allow-incomplete for a partial study)");
  }
  return missing;
}

}  // namespace

MergeSummary merge_study_parts(const std::vector<std::filesystem::path>& parts,
                               const std::filesystem::path& out, ResultRecord record,
                               bool allow_incomplete) {
  if (parts.empty()) throw std::invalid_argument("merge: no parts");
  // Each part's study.json checked against the first's as it is read; of
  // the others only the shard and the wall time are kept (a thousand
  // records would be tens of MB).
  std::vector<StudyPart> read;
  Json shards = Json::array();
  double seconds = 0;
  read.reserve(parts.size());
  for (const std::filesystem::path& dir : parts) {
    StudyPart p = read_study_part(dir);
    if (!read.empty()) {
      const StudyPart& first = read.front();
      if (p.record.settings.at("study") != first.record.settings.at("study")) {
        throw FileError((p.dir / "study.json").string() + ": a different study from " +
                        (first.dir / "study.json").string());
      }
      if (plan_hash(p.record) != plan_hash(first.record)) {
        throw FileError((p.dir / "study.json").string() + ": a different plan (by content) from " +
                        (first.dir / "study.json").string());
      }
    }
    shards.push_back(p.record.settings.at("run").at("shard"));
    seconds += p.result.at("run").at("wall_time_s").get<double>();
    if (!read.empty()) {
      p.result = Json();
      p.record = ResultRecord{};
    }
    read.push_back(std::move(p));
  }
  const StudyPart& first = read.front();
  const Json& study_settings = first.record.settings.at("study");
  StudyDefinition study = named_with_file(
      first.dir / "study.json", [&] { return study_definition_from_json(study_settings); });
  study.replay.output_points = study_settings.at("output_points").get<int>();
  MergeSummary summary;
  summary.missing_shards = check_shards(read, allow_incomplete);
  // Every part's first trial before anything is written: an unreadable or
  // empty part fails here; a bad row further on fails the merge, whose
  // result directory is then never committed.
  ensure_open_files(read.size());
  bool feedback = false;
  for (StudyPart& p : read) {
    open_part_files(p);
    advance(p, study);
    if (!p.head) {
      throw FileError((p.dir / "trials.csv").string() +
                      ": holds no trials (a header alone: an interrupted or empty part)");
    }
    feedback = feedback || p.feedback;
  }
  // The parts' trials in the study's order: each part is in that order, so
  // the next trial is the least of the parts' next ones.
  SummaryBuilder summarized(study_settings.contains("linear") ? &study : nullptr);
  const std::size_t written = write_trial_files(
      out, feedback, study.replay.output_points, [&](const StudyRecordSink& sink) {
        using Next = std::pair<std::size_t, std::size_t>;  // global index, part
        std::priority_queue<Next, std::vector<Next>, std::greater<>> next;
        for (std::size_t p = 0; p < read.size(); ++p) next.emplace(read[p].head_index, p);
        while (!next.empty()) {
          const std::size_t i = next.top().second;
          next.pop();
          sink(*read[i].head);
          summarized.add(*read[i].head);
          advance(read[i], study);
          if (read[i].head) next.emplace(read[i].head_index, i);
        }
      });
  summary.trials = written;
  summary.expected = study.arms.size() * study.levels.size() * study.trials;
  std::vector<SummaryRow> rows = summarized.finish();
  if (study_settings.contains("linear")) {
    // The prediction's rows and linear.csv depend on the study and plan
    // alone, the same in every part.
    const TextTable part = read_text_csv(first.dir / "summary.csv");
    for (const auto& cells : part.rows) {
      if (cells.at(part.column("metric")).rfind("linear_", 0) != 0) continue;
      const std::string where = (first.dir / "summary.csv").string();
      const auto number = [&](const char* c) {
        return cell_number(cells.at(part.column(c)), [&] { return where; });
      };
      rows.push_back({cells.at(part.column("arm")), StudySide::direct, *number("level"),
                      cells.at(part.column("metric")), static_cast<std::size_t>(*number("n")),
                      number("mean"), number("median"), number("p95"), number("rate"),
                      number("rate_low"), number("rate_high")});
    }
    write_text_csv(out / "linear.csv", read_text_csv(first.dir / "linear.csv"));
  }
  write_summary_csv(out / "summary.csv", rows);
  // The parts' own record (their study and plan), as the merge's settings.
  record.settings = first.record.settings;
  record.inputs.insert(record.inputs.begin(), first.record.inputs.begin(),
                       first.record.inputs.end());
  Json merged = first.result;
  merged["record"] = record_json(record);
  merged["run"] = {{"parts", Json::array()},
                   {"shards", shards},
                   {"missing_shards", summary.missing_shards},
                   {"trials", written},
                   {"complete", summary.trials == summary.expected},
                   {"wall_time_s_summed", seconds}};
  for (const std::filesystem::path& p : parts) merged["run"]["parts"].push_back(p.string());
  write_json_file(out / "study.json", merged);
  return summary;
}

}  // namespace gaitlab
