#include "results/study_files.hpp"

#include <gtest/gtest.h>

#include "support/plans.hpp"

#include "optim/first_step_problem.hpp"
#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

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
  // As gaitlab merge does: read the parts back, sort, summarize.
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

}  // namespace
}  // namespace gaitlab
