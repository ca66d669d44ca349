#include "experiments/gain_scan.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "support/plans.hpp"
#include "support/studies.hpp"

namespace gaitlab {
namespace {

StudyDefinition torque_noise_study(int trials) {
  StudyDefinition s = test::sampled_study(trials, 4);
  StudyArm arm;
  arm.name = "noise";
  arm.direct.torque_noise = 1;
  s.arms = {arm};
  return s;
}

GainScanSettings pd_scan() {
  GainScanSettings g;
  g.feedback.law = FeedbackLaw::pd;
  g.omegas = {5, 40};
  g.delays = {0};
  g.criterion = ScanCriterion::fall;
  g.bisection_steps = 3;
  return g;
}

TEST(GainScan, BisectsTheLeastOmegaBetweenAFailingAndAPassingPoint) {
  // 1 % torque noise on the default plan falls open loop and at omega = 5;
  // a PD loop at 40 rad/s holds every trial. The window's lower edge must be
  // an evaluated omega whose rate is at most the target, with its bracket an
  // evaluated omega whose rate is above it, each bisection point between.
  const StudyDefinition study = torque_noise_study(12);
  const GainScanSettings scan = pd_scan();
  RunSettings run;
  run.threads = 1;
  const GainScanResult r = run_gain_scan(FiveLinkModel(), test::reference_plan(), study, scan, run);
  ASSERT_EQ(r.windows.size(), 1u);
  const GainWindow& w = r.windows[0];
  ASSERT_TRUE(w.least_omega && w.least_bracket);
  EXPECT_LT(*w.least_bracket, *w.least_omega);
  EXPECT_FALSE(w.greatest_omega);  // no delay: nothing fails again up to 40 rad/s
  ASSERT_EQ(r.points.size(), 2u + 3u);
  EXPECT_EQ(r.trials_run, 5u * 12u);
  for (std::size_t i = 1; i < r.points.size(); ++i) {
    EXPECT_LT(r.points[i - 1].omega, r.points[i].omega);  // by omega
  }
  for (const GainScanPoint& p : r.points) {
    EXPECT_EQ(p.trials, 12u);
    EXPECT_EQ(p.bisection, p.omega != 5 && p.omega != 40);
    if (p.omega == *w.least_omega) {
      EXPECT_LE(p.rate, scan.target_rate);
    }
    if (p.omega == *w.least_bracket) {
      EXPECT_GT(p.rate, scan.target_rate);
    }
    EXPECT_LE(p.rate_low, p.rate);
    EXPECT_GE(p.rate_high, p.rate);
  }
  EXPECT_EQ(r.points.front().rate, 1.0);  // omega 5 holds no trial
  EXPECT_EQ(r.points.back().rate, 0.0);
  // The window's floor, at its least omega: trial 0 against the same trial
  // at 1/100 of the default rtol 1e-9, with more steps. Local errors of
  // 1e-9 amplified by at most the open loop's sigma_1 ~ 7e4 over the step
  // (docs/sensitivity.md; the loop amplifies less) are < 1e-4 of the
  // deviation the point reports (measured 2e-6 of it).
  EXPECT_EQ(w.floor_omega, *w.least_omega);
  EXPECT_EQ(w.floor.rtol, 1e-9);
  EXPECT_GT(w.floor.steps, 0);
  EXPECT_GT(w.floor.tight_steps, w.floor.steps);
  for (const GainScanPoint& p : r.points) {
    if (p.omega == *w.least_omega) {
      EXPECT_GT(p.median_max_deviation, 0.1);  // deg: the regime the bound speaks of
      EXPECT_LT(w.floor.floor_deg, 1e-4 * p.median_max_deviation);
    }
  }

  // The same points on two threads (each trial's record depends on its index).
  run.threads = 2;
  const GainScanResult two =
      run_gain_scan(FiveLinkModel(), test::reference_plan(), study, scan, run);
  ASSERT_EQ(two.points.size(), r.points.size());
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    EXPECT_EQ(two.points[i].omega, r.points[i].omega);
    EXPECT_EQ(two.points[i].violations, r.points[i].violations);
    EXPECT_EQ(two.points[i].median_share, r.points[i].median_share);
  }
}

TEST(GainScan, RefusesBadSettings) {
  GainScanSettings g = pd_scan();
  g.feedback.law = FeedbackLaw::none;
  EXPECT_THROW(validate(g), std::invalid_argument);
  g = pd_scan();
  g.omegas = {10, 5};
  EXPECT_THROW(validate(g), std::invalid_argument);
  g = pd_scan();
  g.delays = {2};
  EXPECT_THROW(validate(g), std::invalid_argument);
  g = pd_scan();
  g.target_rate = 0;
  EXPECT_THROW(validate(g), std::invalid_argument);
  EXPECT_THROW(parse_scan_criterion("scuff"), std::invalid_argument);
  // An arm that closes its own loop is not the scan's to close.
  StudyDefinition s = torque_noise_study(2);
  s.arms[0].direct.feedback.law = FeedbackLaw::pd;
  EXPECT_THROW(run_gain_scan(FiveLinkModel(), test::reference_plan(), s, pd_scan(), RunSettings{}),
               std::invalid_argument);
}

}  // namespace
}  // namespace gaitlab
