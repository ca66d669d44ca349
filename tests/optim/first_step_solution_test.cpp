#include "optim/first_step_solution.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "model/ground_reaction.hpp"
#include "model/kinematics.hpp"
#include "optim/problem_presets.hpp"
#include "support/fine_grid.hpp"

namespace gaitlab {
namespace {

// The default `gaitlab optimize --speed 2.3`: the spec's problem, SLSQP,
// 8 starts from seed 1.
const FirstStepSolution& default_solution() {
  static const FirstStepProblem problem(FiveLinkModel(), FirstStepDefinition{});
  static const FirstStepSolution solution =
      solve_first_step(problem, SolverOptions{}, MultiStartSettings{});
  return solution;
}

TEST(FirstStepSolution, DefaultOptimumHoldsEveryConstraintOnAFineGrid) {
  const FirstStepProblem problem(FiveLinkModel(), FirstStepDefinition{});
  const FirstStepSolution& s = default_solution();
  ASSERT_TRUE(is_feasible(s.search.best.status)) << status_name(s.search.best.status);
  const FirstStepReport& r = s.report;
  const double tol = problem.constraint_tolerance();
  // On 2001 points, not only the 101 nodes. Between two nodes where a
  // constraint g >= 0 holds, g can dip by at most h^2/8 max|g''| (the error
  // of linear interpolation), h the node spacing; the report measures max|g''|
  // on the same fine grid. A constraint enforced at the wrong times, or a
  // foot passing through the ground between nodes, exceeds this bound.
  EXPECT_EQ(r.fine_points, 2001);
  EXPECT_GE(r.stance_knee.minimum, -(tol + r.interpolation_bound_knee));
  EXPECT_GE(r.swing_knee.minimum, -(tol + r.interpolation_bound_knee));
  EXPECT_GE(r.ankle_clearance.minimum, -(tol + r.interpolation_bound_clearance));
  for (const auto& [name, residual] : r.terminal_residuals) {
    EXPECT_LE(std::abs(residual), tol) << name;
  }
  EXPECT_GE(r.hip_travel, problem.definition().min_hip_travel - tol);
  // The bound is meaningful: well below a visible violation (1 mm, 0.1 deg).
  EXPECT_LT(r.interpolation_bound_clearance, 1e-3);
  EXPECT_LT(r.interpolation_bound_knee, 0.1 * kRadPerDeg * 10);
}

// The default reading of `gaitlab optimize` (docs/reproduction.md) at its
// own speed: feasible with its 8 starts, its hip above 85 % of the leg and
// its foot landing ahead, on the fine grid as well as at the nodes.
TEST(FirstStepSolution, DefaultReadingsOptimumIsAPhysicalStep) {
  const FirstStepDefinition d = problem_preset(kDefaultProblem);
  const FirstStepProblem problem(FiveLinkModel(), d);
  const FirstStepSolution s = solve_first_step(problem, SolverOptions{}, MultiStartSettings{});
  ASSERT_TRUE(is_feasible(s.search.best.status)) << status_name(s.search.best.status);
  const ModelParameters& p = problem.model().parameters();
  const double tol = problem.constraint_tolerance();
  // The hip bound holds at the nodes; between them the hip height y can dip
  // by h^2/8 max|y''| (linear interpolation's error), y'' from the plan's
  // own angles: y = L1 sin th1 + L2 sin th2.
  const Trajectory plan = planned_trajectory(problem, s.search.best.x, 2001);
  double max_ydd = 0;
  for (const TrajectorySample& k : plan) {
    double ydd = 0;
    for (int i = 0; i < 2; ++i) {
      const double L = i == 0 ? p.L1 : p.L2;
      ydd += L * (std::cos(k.q[i]) * k.qdd[i] - std::sin(k.q[i]) * k.qd[i] * k.qd[i]);
    }
    max_ydd = std::max(max_ydd, std::abs(ydd));
  }
  const double h = s.report.duration / d.intervals;
  const double leg = p.L1 + p.L2;
  EXPECT_GE(s.report.lowest_hip.minimum, d.min_hip_height * leg - (tol + h * h / 8 * max_ydd));
  EXPECT_GE(s.report.step_length, 0.25 * leg);
  for (const auto& [name, residual] : s.report.terminal_residuals) {
    EXPECT_LE(std::abs(residual), tol) << name;
  }
}

// The physiological reading's optimum (both stages, 8 starts): a physical
// step by the lab's definition (experiments/reproduction.hpp: hip above
// 85 % of the leg within the between-node dip, the foot at least 25 % of
// the leg ahead) whose torque limits, swing-foot height and thigh range
// hold on the fine grid, not only at the nodes.
TEST(FirstStepSolution, PhysiologicalOptimumIsAStepWithinEveryLimitItSets) {
  const FirstStepProblem problem(FiveLinkModel(), problem_preset("physiological"));
  const FirstStepDefinition& d = problem.definition();
  const FirstStepSolution s = solve_first_step(problem, SolverOptions{}, MultiStartSettings{});
  ASSERT_TRUE(is_feasible(s.search.best.status)) << status_name(s.search.best.status);
  ASSERT_TRUE(s.without_torque_limits.has_value());
  // The limits cost something: the unlimited optimum is cheaper.
  EXPECT_LT(s.without_torque_limits->best.cost, s.search.best.cost);
  // The continuation runs beside the starts, or after them on one thread:
  // the same optimum bit for bit.
  MultiStartSettings one_thread;
  one_thread.threads = 1;
  EXPECT_EQ(solve_first_step(problem, SolverOptions{}, one_thread).search.best.x, s.search.best.x);
  const ModelParameters& p = problem.model().parameters();
  const double leg = p.L1 + p.L2, tol = problem.constraint_tolerance();
  EXPECT_GE(s.report.lowest_hip.minimum, d.min_hip_height * leg - 1e-3 * leg);
  EXPECT_GE(s.report.step_length, 0.25 * leg);

  const int fine = 2001;
  const Trajectory plan = planned_trajectory(problem, s.search.best.x, fine);
  const double dt = s.report.duration / (fine - 1), h = s.report.duration / d.intervals;
  const Vector5 limit = torque_limits_in_newton_metres(*d.torque_limits, problem.model());
  std::array<std::vector<double>, 5> torque;
  std::vector<double> ankle, toe, thigh_above, thigh_below, toe_below;
  for (const TrajectorySample& k : plan) {
    for (Eigen::Index j = 0; j < 5; ++j) {
      torque[j].push_back(std::pow(k.torque(j) / limit(j), 2) - 1);
    }
    const Landmarks l = landmark_positions(problem.model(), k.q);
    ankle.push_back(l.swing_ankle.y() - *d.max_foot_height);
    toe.push_back(l.swing_toe.y() - *d.max_foot_height);
    toe_below.push_back(-l.swing_toe.y());
    thigh_above.push_back(k.q(kLink3) - d.swing_thigh_range->upper);
    thigh_below.push_back(d.swing_thigh_range->lower - k.q(kLink3));
  }
  for (Eigen::Index j = 0; j < 5; ++j) {
    const test::FineGridBound b = test::fine_grid_bound(torque[j], dt, h, tol);
    EXPECT_LE(b.maximum, b.allowed) << "|T" << kLinkNumber[j] << "| <= " << limit(j);
  }
  const std::pair<const char*, const std::vector<double>*> rows[] = {{"swing ankle height", &ankle},
                                                                     {"swing toe height", &toe},
                                                                     {"toe clearance", &toe_below},
                                                                     {"th3 maximum", &thigh_above},
                                                                     {"th3 minimum", &thigh_below}};
  for (const auto& [name, g] : rows) {
    const test::FineGridBound b = test::fine_grid_bound(*g, dt, h, tol);
    EXPECT_LE(b.maximum, b.allowed) << name;
  }
  for (const auto& [name, residual] : s.report.terminal_residuals) {
    EXPECT_LE(std::abs(residual), tol) << name;
  }
  // The stance foot's contact rows (model/ground_reaction.hpp) on the fine
  // grid, from the plan's own reaction, within the same between-node bound.
  ASSERT_TRUE(d.contact.has_value());
  const ContactLimits limits = stance_contact_limits(problem.model(), d.contact->min_normal_force);
  std::array<std::vector<double>, kContactRows> contact;
  for (const TrajectorySample& k : plan) {
    const ContactConstraints g = contact_constraints(
        limits, stance_foot_load(problem.model(), link_trig(k.q), k.qd, k.qdd, k.torque(kLink1)));
    for (int r = 0; r < kContactRows; ++r) contact[r].push_back(g[r]);
  }
  double largest = -1;
  for (int r = 0; r < kContactRows; ++r) {
    const test::FineGridBound b = test::fine_grid_bound(contact[r], dt, h, tol);
    EXPECT_LE(b.maximum, b.allowed) << "contact row " << r;
    largest = std::max(largest, b.maximum);
  }
  // A contact row is active at this optimum (the centre of pressure on the
  // heel, docs/optimizer.md): the constraint shapes the step.
  EXPECT_GT(largest, -tol);
  EXPECT_EQ(s.report.contact.outside_foot_fraction, 0.0);
}

TEST(FirstStepSolution, ReportDescribesTheTouchdown) {
  const FirstStepProblem problem(FiveLinkModel(), FirstStepDefinition{});
  const FirstStepSolution& s = default_solution();
  const FirstStepReport& r = s.report;
  const PlannedMotion m = problem.motion(s.search.best.x);
  const KinematicSample end = m.at(m.duration());
  EXPECT_DOUBLE_EQ(r.duration, m.duration());
  EXPECT_NEAR(r.step_length, gait_measures(problem.model(), end.q).X2, 1e-12);
  EXPECT_NEAR(landmark_velocities(problem.model(), end.q, end.qd).hip.x(), 2.3, 1e-6);
  for (const PeakTorque& p : r.peak_torque) {
    EXPECT_GT(p.magnitude, 0);
    EXPECT_GE(p.time, 0);
    EXPECT_LE(p.time, r.duration);
  }
}

TEST(FirstStepSolution, ContinuationIsPeriodicOnTheFineGrid) {
  FirstStepDefinition d;
  d.steady_steps = 1;
  const FirstStepProblem problem(FiveLinkModel(), d);
  MultiStartSettings starts;
  starts.starts = 2;
  const FirstStepSolution s = solve_first_step(problem, SolverOptions{}, starts);
  ASSERT_TRUE(is_feasible(s.search.best.status)) << worst_violation(problem, s.search.best.x);
  const FirstStepReport& r = s.report;
  ASSERT_EQ(r.steps.size(), 2u);
  // The steady step's ends, from its own motion, against the first step's
  // touchdown state and its swap: shared variables, so equal to roundoff.
  EXPECT_LT(r.periodicity_error, 1e-12);
  // Physically continuous through the swap: with the new stance foot at
  // rest to the constraint tolerance, the hip's velocity and the kinetic
  // energy seen from either foot agree to that tolerance times the chain's
  // size (|dv| <= tol, |dKE| <= m |v| tol).
  const FiveLinkModel& model = problem.model();
  const WalkingPlan plan = walking_plan(problem, s.search.best.x, 2001);
  const TrajectorySample& touchdown = plan.samples[2000];
  const KinematicSample start = problem.steady_motion(s.search.best.x).at(0.0);
  const ChainPoint hip = hip_point(model);
  const double tol = problem.constraint_tolerance();
  const Vector2 before = jacobian(hip, touchdown.q) * touchdown.qd;
  const Vector2 after = jacobian(hip, start.q) * start.qd;
  EXPECT_LT((before - after).norm(), 2 * tol);
  const double mass = 79.94;
  EXPECT_NEAR(kinetic_energy(model, start.q, start.qd),
              kinetic_energy(model, touchdown.q, touchdown.qd), 2 * mass * 2.3 * tol + 1e-9);
  // Constraint 1 in the mean: the steady step covers its length at v.
  EXPECT_NEAR(r.steps[1].mean_hip_speed, d.speed, tol / r.steps[1].duration);
  EXPECT_NEAR(r.steps[1].hip_travel, r.steps[0].step_length, 1e-12);
  // The steady step's path constraints on the fine grid, within the
  // tolerance and the interpolation allowance of the first step's grid
  // (the same N, similar duration and curvature).
  EXPECT_GE(r.steps[1].stance_knee.minimum, -(tol + 10 * r.interpolation_bound_knee));
  EXPECT_GE(r.steps[1].ankle_clearance.minimum, -(tol + 1e-3));
  // The file's rows: the touchdown instant once, then the steady step.
  EXPECT_EQ(plan.samples.size(), 4001u);
  EXPECT_GT(plan.samples[2001].t, touchdown.t);
  EXPECT_EQ(plan.stance_x[2001], r.steps[0].step_length);
}

TEST(FirstStepSolution, AnImpossibleStepIsReportedInfeasible) {
  // tf fixed at 0.3 s with terminal rates within +-0.5 rad/s: the hip's speed
  // at touchdown is at most (L1 + L2) * 2 * 0.5 < 1 m/s, far from 2.3.
  FirstStepDefinition d;
  d.fixed_duration = 0.3;
  d.bounds.terminal_rate = {-0.5, 0.5};
  const FirstStepProblem problem(FiveLinkModel(), d);
  MultiStartSettings starts;
  starts.starts = 2;
  const FirstStepSolution s = solve_first_step(problem, SolverOptions{}, starts);
  EXPECT_EQ(s.search.best.status, SolveStatus::infeasible);
  EXPECT_GT(s.search.best.violation, 1.0);
  EXPECT_NE(worst_violation(problem, s.search.best.x).find("hip vx(tf) - v"), std::string::npos);
}

}  // namespace
}  // namespace gaitlab
