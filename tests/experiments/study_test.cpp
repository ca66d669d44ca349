#include <gtest/gtest.h>

#include <map>
#include <numbers>

#include "experiments/study_floors.hpp"
#include "experiments/study_runner.hpp"
#include "optim/first_step_problem.hpp"
#include "results/trials_csv.hpp"
#include "support/plans.hpp"
#include "support/studies.hpp"
#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

using test::rough_plan;

using test::read_text;
using test::TempDir;

StudyArm direct_arm(const std::string& name, DirectPerturbation p) {
  StudyArm a;
  a.name = name;
  a.side = StudySide::direct;
  a.direct = p;
  return a;
}

StudyArm inverse_arm(const std::string& name, Differentiation m) {
  StudyArm a;
  a.name = name;
  a.side = StudySide::inverse;
  a.inverse.method = m;
  return a;
}

StudyDefinition small_study() {
  StudyDefinition s;
  s.levels = {0.0, 0.01};
  s.trials = 4;
  s.seed = 3;
  s.replay.input = ReplayInput::sampled;
  DirectPerturbation noise, model, start;
  noise.torque_noise = 1;
  model.model_error = 1;
  start.initial_angle = 0.1;
  s.arms = {direct_arm("noise", noise), direct_arm("model", model), direct_arm("start", start),
            inverse_arm("central", Differentiation::central),
            inverse_arm("butterworth", Differentiation::butterworth)};
  return s;
}

// A shard's trials of each arm, against counting the global indices.
TEST(Study, ShardTrialsOfAnArmCountTheShardsIndices) {
  StudyDefinition s;
  s.levels = {0, 0.01, 0.02};
  s.trials = 7;
  s.arms.resize(3);
  const std::size_t per_arm = 21;
  for (int count : {1, 2, 5, 21, 40, 70}) {
    for (int index = 0; index < count; ++index) {
      for (std::size_t a = 0; a < 3; ++a) {
        std::size_t n = 0;
        for (std::size_t g = a * per_arm; g < (a + 1) * per_arm; ++g) {
          n += g % static_cast<std::size_t>(count) == static_cast<std::size_t>(index);
        }
        EXPECT_EQ(shard_trials_of_arm(s, {index, count}, a), n) << index << "/" << count;
      }
    }
  }
}

TEST(Study, ZeroNoiseReproducesTheUnperturbedReplayExactly) {
  const FiveLinkModel model;
  const PlannedMotion plan = rough_plan();
  const StudyDefinition study = small_study();
  const StudyContext context(model, plan, study);
  ReplaySettings settings = study.replay;
  settings.input = ReplayInput::sampled;
  const ReplayResult unperturbed = replay(model, plan, settings);
  for (std::size_t arm = 0; arm < 3; ++arm) {
    for (int trial = 0; trial < 2; ++trial) {
      const TrialRecord r = context.run(arm, 0, trial);  // level 0
      EXPECT_EQ(*r.max_deviation, unperturbed.max_angle_deviation * 180 / std::numbers::pi);
      EXPECT_EQ(*r.end_time, unperturbed.simulation.trajectory.back().t);
      EXPECT_EQ(*r.steps, static_cast<double>(unperturbed.simulation.stats.steps));
    }
  }
}

TEST(Study, NoiseChangesTheOutcomeAndTrialsDiffer) {
  const StudyContext context(FiveLinkModel(), rough_plan(), small_study());
  const TrialRecord a = context.run(0, 1, 0), b = context.run(0, 1, 1), zero = context.run(0, 0, 0);
  EXPECT_NE(*a.max_deviation, *zero.max_deviation);
  EXPECT_NE(*a.max_deviation, *b.max_deviation);
  // The same (seed, level, trial) is the same trial, whenever it runs.
  EXPECT_EQ(*context.run(0, 1, 0).max_deviation, *a.max_deviation);
}

TEST(Study, OneAndTwoThreadsGiveIdenticalTrials) {
  TempDir dir;
  const StudyContext context(FiveLinkModel(), rough_plan(), small_study());
  RunSettings one, two;
  one.threads = 1;
  two.threads = 2;
  write_trials_csv(dir / "one.csv", run_trials(context, one));
  write_trials_csv(dir / "two.csv", run_trials(context, two));
  EXPECT_EQ(read_text(dir / "one.csv"), read_text(dir / "two.csv"));
}

// The closed-loop tests' study (seed 5), its arms added by each test.
StudyDefinition sampled_noise_study(int trials) { return test::sampled_study(trials, 5); }

TEST(Study, ClosedLoopArmsAreDeterministicAndPairedWithTheOpenLoop) {
  // Torque noise on an open-loop arm and on the same arm with a noisy
  // computed-torque loop: the loop's record columns and rows, one and two
  // threads identical, the trials file read back whole, and the loop
  // holding the plan far closer than the open loop on the same noise.
  StudyDefinition s = sampled_noise_study(4);
  DirectPerturbation open, closed;
  open.torque_noise = closed.torque_noise = 1;
  closed.feedback.law = FeedbackLaw::computed_torque;
  closed.feedback.omega = 15;
  closed.feedback.angle_noise = 1e-3;
  s.arms = {direct_arm("open", open), direct_arm("closed", closed)};
  validate(s);
  const StudyContext context(FiveLinkModel(), test::reference_plan(), s);
  RunSettings one, two;
  one.threads = 1;
  two.threads = 2;
  TempDir dir;
  const std::vector<TrialRecord> records = run_trials(context, one);
  write_trials_csv(dir / "one.csv", records);
  write_trials_csv(dir / "two.csv", run_trials(context, two));
  EXPECT_EQ(read_text(dir / "one.csv"), read_text(dir / "two.csv"));
  const std::vector<TrialRecord> back = read_trials_csv(dir / "one.csv");
  ASSERT_EQ(back.size(), records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    EXPECT_EQ(back[i].feedback_share, records[i].feedback_share);
    EXPECT_EQ(records[i].feedback_share.has_value(), records[i].arm == "closed");
    if (records[i].arm == "closed") {
      EXPECT_LT(*records[i].max_deviation, 0.2 * *records[i - s.trials].max_deviation);
    }
  }
  bool share_row = false;
  for (const SummaryRow& r : summarize(records)) {
    share_row = share_row || (r.arm == "closed" && r.metric == "feedback_torque_share");
    EXPECT_FALSE(r.arm == "open" && r.metric == "feedback_torque_share");
  }
  EXPECT_TRUE(share_row);
  // An open-loop study keeps its columns.
  s.arms = {direct_arm("open", open)};
  const StudyContext open_only(FiveLinkModel(), test::reference_plan(), s);
  write_trials_csv(dir / "open.csv", run_trials(open_only, one));
  EXPECT_EQ(read_text(dir / "open.csv").find("feedback"), std::string::npos);
  // linear = on refuses a closed-loop arm.
  s.arms = {direct_arm("closed", closed)};
  s.linear = true;
  EXPECT_THROW(validate(s), std::invalid_argument);
}

TEST(Study, ALoopsToleranceFactorLoosensItsTrialsAndItsFloorIsMeasuredThere) {
  // The same noisy pd loop at the study's tolerance and at 100 times it.
  // At one tolerance the loop resolves its own transients far below what is
  // reported (docs/feedback.md, "Performance"), so loosening it must save
  // steps; the study's floors then give each arm's trial floor at the
  // tolerance the arm integrates at. Bound: at 100 x 1e-9 the loop's
  // integration error was measured at ~1e-6 deg (three seeds, against rtol
  // 1e-13); 1e-4 deg leaves two decades and is still four below the 1 deg
  // threshold the study reports times to.
  StudyDefinition s = sampled_noise_study(1);
  DirectPerturbation open, closed, loose;
  open.torque_noise = closed.torque_noise = loose.torque_noise = 1;
  closed.feedback.law = loose.feedback.law = FeedbackLaw::pd;
  closed.feedback.omega = loose.feedback.omega = 30;
  loose.feedback.tolerance_factor = 100;
  s.arms = {direct_arm("open", open), direct_arm("closed", closed), direct_arm("loose", loose)};
  validate(s);
  const StudyContext context(FiveLinkModel(), test::reference_plan(), s);
  const TrialRecord at_one = context.run(1, 0, 0), at_hundred = context.run(2, 0, 0);
  EXPECT_LT(*at_hundred.steps, *at_one.steps);
  const StudyFloors all = study_floors(context);
  ASSERT_TRUE(all.trials.has_value());
  const std::map<std::string, StudyContext::TrialFloor> floors(all.trials->arms.begin(),
                                                               all.trials->arms.end());
  EXPECT_DOUBLE_EQ(floors.at("open").rtol, s.replay.integrator.rtol);
  EXPECT_DOUBLE_EQ(floors.at("loose").rtol, 100 * s.replay.integrator.rtol);
  EXPECT_DOUBLE_EQ(floors.at("loose").atol, 100 * s.replay.integrator.atol);
  EXPECT_EQ(static_cast<double>(floors.at("loose").steps), *at_hundred.steps);
  for (const char* arm : {"open", "closed", "loose"}) {
    const double floor = floors.at(arm).floor_deg;
    EXPECT_TRUE(std::isfinite(floor)) << arm;
    EXPECT_LT(floor, 1e-4) << arm;
  }
  // A factor outside [1e-4, 1e4] is refused by name.
  loose.feedback.tolerance_factor = 0;
  EXPECT_THROW(validate(loose.feedback), std::invalid_argument);
}

TEST(Study, InverseArmsShareTheirNoiseAcrossMethods) {
  // Common random numbers: at one (level, trial) every inverse arm measures
  // the same noisy angles, so methods differ by the method alone. Two arms
  // with the same method therefore agree exactly.
  StudyDefinition s = small_study();
  s.arms.push_back(inverse_arm("central_again", Differentiation::central));
  const StudyContext context(FiveLinkModel(), rough_plan(), s);
  const TrialRecord a = context.run(3, 1, 2), b = context.run(5, 1, 2);
  EXPECT_EQ(a.rms_error, b.rms_error);
  // Without noise, central differences of the exact plan err only by their
  // O(h^2) truncation: far below the noisy case.
  EXPECT_LT(*context.run(3, 0, 0).relative_rms_error, 0.01 * *a.relative_rms_error);
}

TEST(Study, AZeroLevelReportsTheNumericalFloorOnBothSides) {
  // Level 0 perturbs nothing, so what is left is the instruments alone.
  // Direct, exact input: the replay is the numerical floor's own run at the
  // study's settings (the same computation, so the same bits), and on the
  // default plan within 0.01 deg (tests/integrators/replay_test.cpp).
  // Inverse, a quintic spline told the noise is 0: it interpolates, and in
  // the interior interpolation errs in acceleration by O(h^4 max|th^(6)|):
  // with h = 0.01 s and |th^(6)| ~ (4 pi / tf)^6 0.5 rad ~ 5e6 rad/s^6 (the
  // second Fourier term at its bound), about 1e-3 rad/s^2 before the
  // spline's small constant, so torques err by inertias of at most ~10 kg
  // m^2 times that: 1e-2 N m, 2e-5 of the 521 N m peak. The bound below is
  // that (1e-4 relative, a factor 5 for the constant). Over the whole step
  // the start from rest adds its acceleration jump (the plan leaves rest
  // with |qdd| up to ~140 rad/s^2), which no differentiator resolves: that
  // is the record's own floor, and why "interior" is reported.
  StudyDefinition s;
  s.levels = {0.0};
  s.trials = 2;
  s.replay.input = ReplayInput::exact;
  DirectPerturbation model;
  model.model_error = 1;
  StudyArm spline = inverse_arm("spline", Differentiation::spline);
  spline.inverse.settings.spline.criterion = SplineCriterion::known_variance;
  s.arms = {direct_arm("model", model), spline};
  const PlannedMotion& plan = test::reference_plan();
  const StudyContext context(FiveLinkModel(), plan, s);
  const NumericalFloor floor = numerical_floor(FiveLinkModel(), plan, s.replay);
  const TrialRecord direct = context.run(0, 0, 1);
  EXPECT_EQ(*direct.max_deviation, floor.max_deviation * 180 / std::numbers::pi);
  EXPECT_LT(*direct.max_deviation, 0.01);
  const TrialRecord inverse = context.run(1, 0, 1);
  EXPECT_LT(*inverse.interior_relative_rms_error, 1e-4);
  EXPECT_EQ(context.record().before_source, "rest");
  // The unperturbed runs that study.json records are these trials.
  EXPECT_EQ(context.unperturbed(0).max_deviation, direct.max_deviation);
  EXPECT_EQ(context.unperturbed(1).rms_error, inverse.rms_error);
}

TEST(Study, PerJointErrorsAreRelativeToEachJointsOwnPeak) {
  const StudyContext context(FiveLinkModel(), rough_plan(), small_study());
  const TrialRecord r = context.run(4, 1, 0);  // butterworth, level 0.01
  const Vector5& peaks = context.plan_joint_peak_torque();
  double worst = 0;
  for (std::size_t j = 0; j < 5; ++j) {
    EXPECT_EQ(*r.own_relative_rms_error[j], *r.rms_error[j] / peaks(j));
    worst = std::max(worst, *r.own_relative_rms_error[j]);
  }
  EXPECT_EQ(*r.worst_joint_relative_rms_error, worst);
  EXPECT_EQ(*r.own_relative_rms_error[*r.worst_joint], worst);
  // The aggregate keeps one scale, the plan's largest |T|.
  double largest = 0;
  for (const auto& e : r.rms_error) largest = std::max(largest, *e);
  EXPECT_EQ(*r.relative_rms_error, largest / context.plan_peak_torque());
}

TEST(Study, LargeModelErrorsStillGiveValidModels) {
  StudyDefinition s = small_study();
  s.levels = {0.8};  // multipliers clipped at 5 %, COMs kept on their links
  const StudyContext context(FiveLinkModel(), rough_plan(), s);
  for (int trial = 0; trial < 4; ++trial) EXPECT_NO_THROW(context.run(1, 0, trial));
}

TEST(Study, SummaryStatisticsAreTheTextbookOnes) {
  // Wilson 95 % intervals (Agresti & Coull's examples) and R's type-7 quantiles.
  const auto [lo0, hi0] = wilson_interval(0, 10);
  EXPECT_NEAR(lo0, 0.0, 1e-12);
  EXPECT_NEAR(hi0, 0.27753, 1e-5);
  const auto [lo5, hi5] = wilson_interval(5, 10);
  EXPECT_NEAR(lo5, 0.23659, 1e-5);
  EXPECT_NEAR(hi5, 0.76341, 1e-5);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(percentile({10, 0, 5}, 0.95), 9.5);
}

TEST(Study, TorquePerturbationsNeedSampledTorques) {
  StudyDefinition s = small_study();
  s.replay.input = ReplayInput::exact;
  EXPECT_THROW(StudyContext(FiveLinkModel(), rough_plan(), s), std::invalid_argument);
  s = small_study();
  s.levels = {};
  EXPECT_THROW(validate(s), std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab
