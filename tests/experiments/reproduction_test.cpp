#include "experiments/reproduction.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "model/ground_reaction.hpp"
#include "model/kinematics.hpp"
#include "support/fine_grid.hpp"
#include "support/temp_dir.hpp"

namespace gaitlab {
namespace {

// A report and plan built by hand, so each claim's test is seen to turn on
// the quantity it names.
struct Fixture {
  Trajectory plan;
  FirstStepReport report;
};

Fixture claims_fixture() {
  Fixture f;
  f.report.duration = 1.0;
  const double peaks[5] = {300, 200, 100, 20, 150};  // T1, T2, T3, T4, T6
  for (int j = 0; j < 5; ++j) f.report.peak_torque[j] = {peaks[j], 0.5};
  f.report.peak_torque[0].time = 0.95;
  f.report.straight_stance_knee_fraction = 0.6;
  for (int i = 0; i <= 10; ++i) {
    TrajectorySample s;
    s.t = i / 10.0;
    s.q = s.qd = s.qdd = Vector5::Zero();
    s.torque << 3, 2, 1, 0.5, 1;  // stance (T1, T2, T6) dominate
    f.plan.push_back(s);
  }
  return f;
}

TEST(Reproduction, PaperClaimsTurnOnWhatTheyName) {
  Fixture f = claims_fixture();
  PaperClaims c = paper_claims(f.plan, f.report);
  EXPECT_EQ(c.held(), 4);
  f.report.peak_torque[0].time = 0.85;  // T1's peak before 0.9 tf
  EXPECT_FALSE(paper_claims(f.plan, f.report).largest_is_T1_near_touchdown);
  f = claims_fixture();
  f.report.peak_torque[1].magnitude = 400;  // T2 the largest
  EXPECT_FALSE(paper_claims(f.plan, f.report).largest_is_T1_near_touchdown);
  f = claims_fixture();
  f.report.peak_torque[2].magnitude = 10;  // T3 below T4
  EXPECT_FALSE(paper_claims(f.plan, f.report).T4_smallest);
  f = claims_fixture();
  f.report.straight_stance_knee_fraction = 0.5;  // "more than half": strict
  EXPECT_FALSE(paper_claims(f.plan, f.report).straight_stance_knee);
  f = claims_fixture();
  for (TrajectorySample& s : f.plan) s.torque << 1, 1, 3, 0.5, 1;  // 3 < 9.25
  c = paper_claims(f.plan, f.report);
  EXPECT_FALSE(c.stance_exceeds_swing);
  EXPECT_EQ(c.held(), 3);
}

TEST(Reproduction, WidenedBoxScalesEveryRangeAndKeepsAnglesInAHalfTurn) {
  const SearchBounds b;
  const SearchBounds w = widened(b, 4);
  EXPECT_EQ(w.fourier.upper, 4 * b.fourier.upper);
  EXPECT_EQ(w.acceleration.lower, 4 * b.acceleration.lower);
  EXPECT_EQ(w.terminal_rate.upper, 4 * b.terminal_rate.upper);
  EXPECT_EQ(w.duration.upper, 4 * b.duration.upper);
  EXPECT_EQ(w.duration.lower, b.duration.lower);
  EXPECT_NEAR(w.terminal_angle.lower, 2 * kRadPerDeg, 1e-15);
  EXPECT_NEAR(w.terminal_angle.upper, 178 * kRadPerDeg, 1e-15);
  const SearchBounds same = widened(b, 1);
  EXPECT_NEAR(same.terminal_angle.lower, b.terminal_angle.lower, 1e-15);
  EXPECT_EQ(same.fourier.lower, b.fourier.lower);
}

TEST(Reproduction, RefusesSettingsItCannotRun) {
  ReproductionSettings s;
  EXPECT_NE(test::error_of([&] { validate(s); }).find("variants"), std::string::npos);
  s.variants = {"spec", "paper"};
  EXPECT_NE(test::error_of([&] { validate(s); }).find("unknown problem 'paper'"),
            std::string::npos);
  s.variants = {"spec"};
  s.bounds_scales = {0.5};
  EXPECT_NE(test::error_of([&] { validate(s); }).find("bounds-scales"), std::string::npos);
  s.bounds_scales = {};
  s.starts = 1;
  EXPECT_NE(test::error_of([&] { validate(s); }).find("starts"), std::string::npos);
}

TEST(Reproduction, RunsEachGroupAndPicksTheReadingNearestThePaper) {
  ReproductionSettings s;
  s.variants = {"spec", "hip_height_touchdown"};
  s.starts = 2;
  s.max_starts = 4;
  s.fixed_tf_variants = {"spec"};
  s.fixed_tf_values = {0.61};
  s.paper_era_variants = {"spec"};
  s.paper_era_evaluations = {300};
  s.paper_era_start_tf = {0.6};
  std::vector<std::string> seen;
  const std::vector<ReproductionRow> rows = run_reproduction(
      FiveLinkModel(), s, [&](const ReproductionRow& r) { seen.push_back(r.label()); });
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(seen, (std::vector<std::string>{"spec", "hip_height_touchdown", "spec, tf = 0.61 s",
                                            "spec, NM 300 evals from tf 0.6 s"}));
  // The fixed-tf run holds tf where asked; the paper-era run spends its budget.
  EXPECT_EQ(rows[2].solution.report.duration, 0.61);
  EXPECT_LE(rows[3].solution.search.best.evaluations, 300 + 1);
  // The hip bound at touchdown holds to its tolerance; the spec's step falls below it.
  EXPECT_GE(rows[1].lowest_hip_fraction, 0.85 - 1e-6);
  EXPECT_LT(rows[0].lowest_hip_fraction, 0.85);
  for (const ReproductionRow& r : rows) {
    EXPECT_DOUBLE_EQ(r.lowest_hip_fraction, r.lowest_hip / 0.95);  // L1 + L2 rounds to 0.95 + 1 ulp
  }
  // Whichever is nearer 0.61 s among stable rows; only the bounded one is physical.
  const ReproductionRow* physical =
      closest_to_paper(rows, ReproductionGroup::variant, PhysicalStep{0.85, 0});
  if (rows[1].stable) {
    ASSERT_NE(physical, nullptr);
    EXPECT_EQ(physical->variant, "hip_height_touchdown");
  }
  EXPECT_EQ(closest_to_paper(rows, ReproductionGroup::bounds, std::nullopt), nullptr);
}

// A fixed-tf run also starts from the free optimum: held at the free
// optimum's own tf it cannot do worse (that point is feasible there), so
// its J is at most the free J (1e-9 relative: SLSQP may polish it further).
TEST(Reproduction, FixedTfAtTheFreeOptimumIsNoWorseThanIt) {
  ReproductionSettings s;
  s.variants = {"spec"};
  s.starts = 2;
  s.max_starts = 2;
  const std::vector<ReproductionRow> free = run_reproduction(FiveLinkModel(), s);
  ASSERT_EQ(free.size(), 1u);
  ASSERT_TRUE(is_feasible(free[0].solution.search.best.status));
  s.fixed_tf_variants = {"spec"};
  s.fixed_tf_values = {free[0].solution.report.duration};
  const std::vector<ReproductionRow> rows = run_reproduction(FiveLinkModel(), s);
  ASSERT_EQ(rows.size(), 2u);
  const double free_cost = rows[0].solution.search.best.cost;
  EXPECT_EQ(free_cost, free[0].solution.search.best.cost);  // deterministic
  EXPECT_LE(rows[1].solution.search.best.cost, free_cost * (1 + 1e-9));
  EXPECT_TRUE(is_feasible(rows[1].solution.search.best.status));
}

// The hip-bound scan holds the hip above each value along the path (up to
// the between-node dip the physical filter allows, 1e-3 of the leg) and
// labels its rows by the value.
TEST(Reproduction, HipBoundScanBoundsTheHipThroughout) {
  ReproductionSettings s;
  s.variants = {"spec"};
  s.starts = 2;
  s.max_starts = 2;
  s.hip_bound_variants = {"spec"};
  s.hip_bound_values = {0.8};
  const std::vector<ReproductionRow> rows = run_reproduction(FiveLinkModel(), s);
  ASSERT_EQ(rows.size(), 2u);
  const ReproductionRow& r = rows[1];
  EXPECT_EQ(r.group, ReproductionGroup::hip_bound);
  EXPECT_EQ(r.label(), "spec, hip >= 0.8 leg");
  EXPECT_EQ(r.definition.hip_height_bound, HipHeightBound::path);
  ASSERT_TRUE(is_feasible(r.solution.search.best.status));
  EXPECT_GE(r.lowest_hip_fraction, 0.8 - 1e-3);
  EXPECT_LT(rows[0].lowest_hip_fraction, 0.8);  // the spec's step goes lower unbounded
  s.hip_bound_values = {1.2};
  EXPECT_NE(test::error_of([&] { validate(s); }).find("hip-bound-values"), std::string::npos);
}

// The torque-limit and foot-height scans bound what they name (on the fine
// grid, within the between-node excess h^2/8 max|g''|) and label the rows by
// the value; the spec's unlimited step exceeds both.
TEST(Reproduction, TorqueLimitAndFootHeightScansBoundTheStep) {
  ReproductionSettings s;
  s.variants = {"spec"};
  s.starts = 2;
  s.max_starts = 2;
  s.torque_limit_variants = {"spec"};
  s.torque_limit_values = {2};
  s.foot_height_variants = {"spec"};
  s.foot_height_values = {0.4};
  const std::vector<ReproductionRow> rows = run_reproduction(FiveLinkModel(), s);
  ASSERT_EQ(rows.size(), 3u);
  const FiveLinkModel model;
  const double limit = 2 * model.total_mass();
  const ReproductionRow& limited = rows[1];
  EXPECT_EQ(limited.group, ReproductionGroup::torque_limit);
  EXPECT_EQ(limited.label(), "spec, |T| <= 2 N m/kg");
  const ReproductionRow& low_foot = rows[2];
  EXPECT_EQ(low_foot.group, ReproductionGroup::foot_height);
  EXPECT_EQ(low_foot.label(), "spec, swing foot <= 0.4 m");
  for (const ReproductionRow* r : {&limited, &low_foot}) {
    ASSERT_TRUE(is_feasible(r->solution.search.best.status)) << r->label();
    const FirstStepProblem problem(model, r->definition);
    const int fine = 2001;
    const Trajectory plan = planned_trajectory(problem, r->solution.search.best.x, fine);
    const double dt = r->solution.report.duration / (fine - 1);
    const double h = r->solution.report.duration / r->definition.intervals;
    std::vector<std::vector<double>> g(r == &limited ? 5 : 2);
    for (const TrajectorySample& k : plan) {
      if (r == &limited) {
        for (Eigen::Index j = 0; j < 5; ++j) g[j].push_back(std::pow(k.torque(j) / limit, 2) - 1);
      } else {
        const Landmarks l = landmark_positions(model, k.q);
        g[0].push_back(l.swing_ankle.y() - 0.4);
        g[1].push_back(l.swing_toe.y() - 0.4);
      }
    }
    for (const std::vector<double>& row : g) {
      const test::FineGridBound b =
          test::fine_grid_bound(row, dt, h, problem.constraint_tolerance());
      EXPECT_LE(b.maximum, b.allowed) << r->label();
    }
  }
  double unlimited_peak = 0;
  for (const PeakTorque& p : rows[0].solution.report.peak_torque)
    unlimited_peak = std::max(unlimited_peak, p.magnitude);
  EXPECT_GT(unlimited_peak, limit);
  EXPECT_GT(rows[0].solution.report.highest_toe.minimum, 0.4);
  s.torque_limit_values = {0};
  EXPECT_NE(test::error_of([&] { validate(s); }).find("torque-limit-values"), std::string::npos);
  s.torque_limit_values = {2};
  s.foot_height_values = {-1};
  EXPECT_NE(test::error_of([&] { validate(s); }).find("foot-height-values"), std::string::npos);
}

// The contact scan solves each row on its own model (mu, the sole scaled)
// with the stance foot on the ground: its five contact rows hold on the fine
// grid for that row's foot and mu (within the between-node excess h^2/8
// max|g''|), where the spec's step without contact leaves the sole.
TEST(Reproduction, ContactScanSolvesEachRowOnItsOwnFoot) {
  ReproductionSettings s;
  s.variants = {"spec"};
  s.starts = 2;
  s.max_starts = 2;
  s.contact_variants = {"spec"};
  s.friction_values = {0.8};
  s.foot_length_scales = {2};
  const std::vector<ReproductionRow> rows = run_reproduction(FiveLinkModel(), s);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].group, ReproductionGroup::friction);
  EXPECT_EQ(rows[1].label(), "spec, contact, mu = 0.8");
  EXPECT_EQ(rows[1].parameters.mu, 0.8);
  EXPECT_EQ(rows[2].group, ReproductionGroup::foot_length);
  EXPECT_EQ(rows[2].label(), "spec, contact, foot x2");
  EXPECT_EQ(rows[2].parameters.heel0, 2 * ModelParameters{}.heel0);
  EXPECT_EQ(rows[2].parameters.L0, 2 * ModelParameters{}.L0);
  EXPECT_GT(rows[0].solution.report.contact.outside_foot_fraction, 0.1);
  for (const ReproductionRow* r : {&rows[1], &rows[2]}) {
    ASSERT_TRUE(is_feasible(r->solution.search.best.status)) << r->label();
    const FirstStepProblem problem(FiveLinkModel(r->parameters), r->definition);
    const ContactLimits limits =
        stance_contact_limits(problem.model(), r->definition.contact->min_normal_force);
    const int fine = 2001;
    const Trajectory plan = planned_trajectory(problem, r->solution.search.best.x, fine);
    const double dt = r->solution.report.duration / (fine - 1);
    const double h = r->solution.report.duration / r->definition.intervals;
    std::array<std::vector<double>, kContactRows> g;
    for (const TrajectorySample& k : plan) {
      const ContactConstraints c = contact_constraints(
          limits, stance_foot_load(problem.model(), link_trig(k.q), k.qd, k.qdd, k.torque(kLink1)));
      for (int row = 0; row < kContactRows; ++row) g[row].push_back(c[row]);
    }
    for (int row = 0; row < kContactRows; ++row) {
      const test::FineGridBound b =
          test::fine_grid_bound(g[row], dt, h, problem.constraint_tolerance());
      EXPECT_LE(b.maximum, b.allowed) << r->label() << ", contact row " << row;
    }
  }
  s.friction_values = {0};
  EXPECT_NE(test::error_of([&] { validate(s); }).find("friction-values"), std::string::npos);
}

// The physical filter admits the hip's dip between the nodes (the bound holds
// at the nodes only), up to 1e-3 of the leg, and nothing lower; and it wants
// the foot to land ahead by the given fraction of the leg.
TEST(ClosestToPaper, WantsTheHipUpToTheBetweenNodeDipAndTheFootAhead) {
  auto row = [](double tf, double hip_fraction, double step_fraction) {
    ReproductionRow r;
    r.group = ReproductionGroup::variant;
    r.variant = "tf " + std::to_string(tf);
    r.stable = true;
    r.solution.report.duration = tf;
    r.solution.search.best.status = SolveStatus::converged;
    r.lowest_hip_fraction = hip_fraction;
    r.shortest_step_fraction = step_fraction;
    return r;
  };
  const std::vector<ReproductionRow> rows = {row(1.1, 0.85, 1), row(0.9, 0.86, -0.01),
                                             row(0.86, 0.84997, 1), row(0.7, 0.848, 1),
                                             row(0.62, 0.7, 1)};
  const PhysicalStep physical{0.85, 0.25};
  EXPECT_EQ(closest_to_paper(rows, ReproductionGroup::variant, std::nullopt)->variant,
            rows[4].variant);
  EXPECT_EQ(closest_to_paper(rows, ReproductionGroup::variant, physical)->variant, rows[2].variant);
  EXPECT_FALSE(is_physical_step(rows[1], physical));  // the foot lands behind
  EXPECT_FALSE(is_physical_step(rows[3], physical));  // 1.9 mm below: more than a dip
  std::vector<ReproductionRow> infeasible = rows;
  infeasible[2].solution.search.best.status = SolveStatus::infeasible;
  EXPECT_FALSE(is_physical_step(infeasible[2], physical));  // not a solution at all
  std::vector<ReproductionRow> unstable = rows;
  unstable[2].stable = false;
  EXPECT_EQ(closest_to_paper(unstable, ReproductionGroup::variant, physical)->variant,
            rows[0].variant);
}

}  // namespace
}  // namespace gaitlab
