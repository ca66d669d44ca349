#include "results/study_directory.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <new>

#include "experiments/study_run.hpp"
#include "io/json_file.hpp"
#include "io/text_csv.hpp"
#include "options/study_file.hpp"
#include "results/study_merge.hpp"
#include "results/summary_csv.hpp"
#include "results/trials_csv.hpp"
#include "support/plans.hpp"

#include "optim/first_step_problem.hpp"
#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

// The study command's writer: the trials streamed into the directory.
StudyOutcome run_study(const std::filesystem::path& out, const ResultRecord& record,
                       const StudyContext& context, const RunSettings& run) {
  return write_study_directory(out, record, context, run, [&](const StudyRecordSink& sink) {
    return gaitlab::run_study(context, run, sink);
  });
}

// The Python module's: records run first, then written.
void write_study_result(const std::filesystem::path& out, const ResultRecord& record,
                        const StudyContext& context, const std::vector<TrialRecord>& records,
                        const RunSettings& run, double seconds) {
  write_study_directory(out, record, context, run, [&](const StudyRecordSink& sink) {
    return study_outcome(context, records, seconds, sink);
  });
}

using test::rough_plan;

using test::read_text;
using test::TempDir;

StudyDefinition small_study() {
  StudyDefinition s;
  s.levels = {0.0, 0.01};
  s.trials = 4;
  s.seed = 3;
  s.replay.input = ReplayInput::sampled;
  StudyArm noise, model, central;
  noise.name = "noise";
  noise.direct.torque_noise = 1;
  model.name = "model";
  model.direct.model_error = 1;
  central.name = "central";
  central.side = StudySide::inverse;
  central.inverse.method = Differentiation::central;
  s.arms = {noise, model, central};
  return s;
}

TEST(StudyFiles, MergedShardsGiveTheUnshardedFilesBitForBit) {
  TempDir dir;
  const StudyDefinition study = small_study();
  const StudyContext context(FiveLinkModel(), rough_plan(), study);
  const std::vector<TrialRecord> whole = run_trials(context, RunSettings{});
  write_trials_csv(dir / "whole.csv", whole);
  write_summary_csv(dir / "whole_summary.csv", summarize(whole));
  std::vector<TrialRecord> parts;
  for (int i = 0; i < 3; ++i) {
    RunSettings shard;
    shard.shard = {i, 3};
    write_trials_csv(dir / ("part" + std::to_string(i) + ".csv"), run_trials(context, shard));
  }
  // The parts read back, sorted and summarized in memory: what the k-way
  // merge (merge_study_parts) must equal.
  for (int i = 2; i >= 0; --i) {
    const std::vector<TrialRecord> p = read_trials_csv(dir / ("part" + std::to_string(i) + ".csv"));
    parts.insert(parts.end(), p.begin(), p.end());
  }
  sort_trials(parts, study);
  write_trials_csv(dir / "merged.csv", parts);
  write_summary_csv(dir / "merged_summary.csv", summarize(parts));
  EXPECT_EQ(read_text(dir / "merged.csv"), read_text(dir / "whole.csv"));
  EXPECT_EQ(read_text(dir / "merged_summary.csv"), read_text(dir / "whole_summary.csv"));
  // A part given twice is refused.
  std::vector<TrialRecord> twice = read_trials_csv(dir / "part0.csv");
  const std::vector<TrialRecord> again = read_trials_csv(dir / "part0.csv");
  twice.insert(twice.end(), again.begin(), again.end());
  EXPECT_THROW(sort_trials(twice, study), std::invalid_argument);
}

TEST(StudyFiles, TrialFilesRoundTripExactly) {
  TempDir dir;
  const StudyContext context(FiveLinkModel(), rough_plan(), small_study());
  const std::vector<TrialRecord> records = run_trials(context, RunSettings{});
  write_trials_csv(dir / "t.csv", records);
  const std::vector<TrialRecord> back = read_trials_csv(dir / "t.csv");
  ASSERT_EQ(back.size(), records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    EXPECT_EQ(back[i].max_deviation, records[i].max_deviation);
    EXPECT_EQ(back[i].violation_times, records[i].violation_times);
    EXPECT_EQ(back[i].rms_error, records[i].rms_error);
    EXPECT_EQ(back[i].interior_rms_error, records[i].interior_rms_error);
    EXPECT_EQ(back[i].own_relative_rms_error, records[i].own_relative_rms_error);
    EXPECT_EQ(back[i].worst_joint, records[i].worst_joint);
    EXPECT_EQ(back[i].worst_joint_relative_rms_error, records[i].worst_joint_relative_rms_error);
    EXPECT_EQ(back[i].message, records[i].message);
  }
}

// What a streamed study and an in-memory one share byte for byte: every
// file, and study.json but for the run's wall time and rate.
void expect_same_study(const std::filesystem::path& streamed,
                       const std::filesystem::path& in_memory) {
  for (const char* file : {"trials.csv", "deviation_curves.csv", "summary.csv", "linear.csv"}) {
    ASSERT_EQ(std::filesystem::exists(streamed / file), std::filesystem::exists(in_memory / file))
        << file;
    if (std::filesystem::exists(in_memory / file)) {
      EXPECT_EQ(read_text(streamed / file), read_text(in_memory / file)) << file;
    }
  }
  Json a = read_json_file(streamed / "study.json"), b = read_json_file(in_memory / "study.json");
  for (Json* j : {&a, &b}) {
    (*j)["run"].erase("wall_time_s");
    (*j)["run"].erase("trials_per_second");
  }
  EXPECT_EQ(a, b);
}

// The shipped studies (experiments/*.ini, 3 trials per arm and level on the
// test plan), streamed on 2 threads against run_trials on one and
// write_study_result: the reorder buffer, the streaming writers and the
// summary built one arm and level at a time change no byte.
TEST(StudyFiles, StreamedStudiesAreTheInMemoryStudiesByteForByte) {
  TempDir dir;
  const PlannedMotion plan = rough_plan();
  for (const char* name :
       {"torque_noise", "model_error", "kinematic_noise", "paired", "closed_loop"}) {
    SCOPED_TRACE(name);
    StudyOverrides overrides;
    overrides.trials = 3;
    overrides.plan = dir / "unused";
    const StudyDefinition study = load_study_file(std::filesystem::path(GAITLAB_SOURCE_DIR) /
                                                      "experiments" / (std::string(name) + ".ini"),
                                                  overrides)
                                      .study;
    const StudyContext context(FiveLinkModel(), plan, study);
    RunSettings two;
    two.threads = 2;
    const StudyOutcome ran = run_study(dir / name / "streamed", ResultRecord{}, context, two);
    EXPECT_EQ(ran.trials, study.arms.size() * study.levels.size() * 3);
    RunSettings one;
    one.threads = 1;
    const std::vector<TrialRecord> records = run_trials(context, one);
    // The same record of the run (threads 2) so that study.json compares.
    write_study_result(dir / name / "in_memory", ResultRecord{}, context, records, two, 1.0);
    expect_same_study(dir / name / "streamed", dir / name / "in_memory");
  }
}

StudyDefinition inverse_study(int levels, int trials) {
  StudyDefinition s;
  for (int l = 0; l < levels; ++l) s.levels.push_back(0.001 * (l + 1));
  s.trials = trials;
  StudyArm central;
  central.name = "central";
  central.side = StudySide::inverse;
  central.inverse.method = Differentiation::central;
  s.arms = {central};
  return s;
}

// Many shards merged by the k-way merge: 40 parts of one study merge to the
// unsharded files, whichever order the parts are given in.
TEST(StudyFiles, FortyShardsMergeToTheWholeStudy) {
  TempDir dir;
  const StudyDefinition study = small_study();
  const StudyContext context(FiveLinkModel(), rough_plan(), study);
  run_study(dir / "whole", ResultRecord{}, context, RunSettings{});
  std::vector<std::filesystem::path> parts;
  for (int i = 39; i >= 0; --i) {
    RunSettings shard;
    shard.shard = {i, 40};
    parts.push_back(dir / ("part" + std::to_string(i)));
    run_study(parts.back(), ResultRecord{}, context, shard);
  }
  // 24 trials in 40 shards: shards 24 .. 39 are empty, and a merge refuses
  // an empty part; merge the 24 that hold trials, with the others missing.
  std::vector<std::filesystem::path> held(parts.end() - 24, parts.end());
  const MergeSummary m = merge_study_parts(held, dir / "merged", ResultRecord{}, true);
  EXPECT_EQ(m.trials, 24U);
  for (const char* file : {"trials.csv", "deviation_curves.csv", "summary.csv"}) {
    EXPECT_EQ(read_text(dir / "merged" / file), read_text(dir / "whole" / file)) << file;
  }
}

// A part whose rows are not in the study's order (written by hand, say) is
// refused with the row named, and nothing is merged.
TEST(StudyFiles, MergeRefusesAPartOutOfOrder) {
  TempDir dir;
  const StudyContext context(FiveLinkModel(), rough_plan(), small_study());
  for (int i = 0; i < 2; ++i) {
    RunSettings shard;
    shard.shard = {i, 2};
    run_study(dir / ("p" + std::to_string(i)), ResultRecord{}, context, shard);
  }
  TextTable t = read_text_csv(dir / "p1" / "trials.csv");
  std::swap(t.rows[0], t.rows[1]);
  write_text_csv(dir / "p1" / "trials.csv", t);
  try {
    merge_study_parts({dir / "p0", dir / "p1"}, dir / "m", ResultRecord{});
    FAIL() << "merged a part out of order";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "p1" / "trials.csv").string() + ": data row 2"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("study's order"), std::string::npos) << e.what();
  }
}

// The records reach the sink in the study's order on any number of threads;
// a sink that throws stops the run with its exception (no worker is left
// waiting for a record that will not come).
TEST(StudyFiles, StreamedTrialsArriveInOrderAndASinkErrorStopsTheRun) {
  const StudyDefinition study = inverse_study(3, 200);
  const StudyContext context(FiveLinkModel(), rough_plan(), study);
  RunSettings two;
  two.threads = 2;
  std::size_t seen = 0;
  stream_trials(context, two, [&](TrialRecord&& r) {
    EXPECT_EQ(static_cast<std::size_t>(r.level_index) * 200 + r.trial, seen);
    ++seen;
  });
  EXPECT_EQ(seen, 600U);
  std::size_t taken = 0;
  EXPECT_THROW(stream_trials(context, two,
                             [&](TrialRecord&&) {
                               if (++taken == 50) throw std::runtime_error("disk full");
                             }),
               std::runtime_error);
  EXPECT_EQ(taken, 50U);
}

// The summary holds one arm and level's metric values at a time: over 10
// levels of 30 trials its peak is one level's (24 inverse metrics x 30).
TEST(StudyFiles, TheSummaryHoldsOneGroupAtATime) {
  const StudyDefinition study = inverse_study(10, 30);
  const StudyContext context(FiveLinkModel(), rough_plan(), study);
  SummaryBuilder builder;
  stream_trials(context, RunSettings{}, [&](TrialRecord&& r) { builder.add(r); });
  EXPECT_EQ(builder.peak_held_values(), 24U * 30U);
  EXPECT_EQ(builder.finish().size(), 10U * 24U);
}

#if defined(__SANITIZE_ADDRESS__)
#define GAITLAB_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GAITLAB_ASAN 1
#endif
#endif

#ifndef GAITLAB_ASAN
// Bytes of this process's address space now (/proc/self/statm).
std::size_t address_space_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

// Runs `study` of 10^5 inverse trials (one thread) under an address-space
// limit of what the process has now plus 48 MiB; exits 0 when it completes,
// 3 when memory ran out. A child process: the limit must not reach the
// other tests.
[[noreturn]] void run_under_limit(bool streamed, const std::filesystem::path& out) {
  const StudyDefinition study = inverse_study(100, 1000);
  const StudyContext context(FiveLinkModel(), rough_plan(), study);
  RunSettings one;
  one.threads = 1;
  const rlimit limit{address_space_bytes() + (std::size_t{48} << 20),
                     address_space_bytes() + (std::size_t{48} << 20)};
  ::setrlimit(RLIMIT_AS, &limit);
  try {
    if (streamed) {
      run_study(out, ResultRecord{}, context, one);
    } else {
      write_study_result(out, ResultRecord{}, context, run_trials(context, one), one, 1.0);
    }
  } catch (const std::bad_alloc&) {
    std::_Exit(3);
  } catch (const std::exception&) {
    std::_Exit(4);  // std::length_error, a failed write: not what is tested
  }
  std::_Exit(0);
}

#endif  // GAITLAB_ASAN

// Constant memory per trial, measured: 10^5 trials (100 levels of 1,000)
// stream to their files within 48 MiB more than the process holds before,
// where the same trials held in memory (~0.8 KB a record: 80 MB) exceed it.
// The second run is the control: it shows that the limit bites.
TEST(StudyFilesDeathTest, HundredThousandTrialsStreamWithinAFixedMemoryLimit) {
#ifdef GAITLAB_ASAN
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: no RLIMIT_AS under it";
#else
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  TempDir dir;
  EXPECT_EXIT(run_under_limit(true, dir / "streamed"), ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(run_under_limit(false, dir / "in_memory"), ::testing::ExitedWithCode(3), "");
#endif
}

}  // namespace
}  // namespace gaitlab
