#include "optim/first_step_problem.hpp"

#include <gtest/gtest.h>

#include <random>

#include "model/dynamics.hpp"
#include "optim/first_step_solution.hpp"
#include "optim/problem_presets.hpp"
#include "support/temp_dir.hpp"
#include "trajectory/quadrature.hpp"

namespace gaitlab {
namespace {

// A point near the nominal start, perturbed by up to 5 % of each range
// (seeded), so no constraint sits exactly at a kink.
std::vector<double> near_nominal(const FirstStepProblem& p, std::uint64_t seed) {
  std::vector<double> x = p.nominal_start();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] += u(rng) * (p.upper_bounds()[i] - p.lower_bounds()[i]);
  }
  return x;
}

// Compares every analytic derivative with a central difference. Step h_j =
// 1e-6 of variable j's range: truncation ~(h/range)^2 relative, ~1e-12;
// roundoff ~ eps |f| / h_j, allowed 100 times over.
void expect_gradients_match(const FirstStepProblem& p, const std::vector<double>& x) {
  NlpEvaluation e, plus, minus;
  p.evaluate(x, true, e);
  const std::size_t n = x.size();
  ASSERT_EQ(e.cost_gradient.size(), n);
  ASSERT_EQ(e.equality_jacobian.size(), n * p.equality_count());
  ASSERT_EQ(e.inequality_jacobian.size(), n * p.inequality_count());
  const double eps = std::numeric_limits<double>::epsilon();
  for (std::size_t j = 0; j < n; ++j) {
    const double h = 1e-6 * (p.upper_bounds()[j] - p.lower_bounds()[j]);
    std::vector<double> xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    p.evaluate(xp, false, plus);
    p.evaluate(xm, false, minus);
    const auto check = [&](double analytic, double f_plus, double f_minus, double f,
                           const std::string& what) {
      const double fd = (f_plus - f_minus) / (2 * h);
      const double tolerance = 1e-6 * std::abs(fd) + 100 * eps * (std::abs(f) + 1) / h;
      EXPECT_NEAR(analytic, fd, tolerance) << what << " by " << p.variable_names()[j];
    };
    check(e.cost_gradient[j], plus.cost, minus.cost, e.cost, "cost");
    for (std::size_t r = 0; r < p.equality_count(); ++r) {
      check(e.equality_jacobian[r * n + j], plus.equality[r], minus.equality[r], 1.0,
            p.equality_names()[r]);
    }
    for (std::size_t r = 0; r < p.inequality_count(); ++r) {
      // A torque row (T_j / limit_j)^2 - 1 rounds like (T_scale / limit)^2:
      // T sums gravity moments up to m g (L1 + L2) ~ 750 N m, some 3 times
      // the limits, so its rounding is ~10 times an O(1) value's. So does
      // the centre of pressure's row, ((T1 - c Fy) / (W h))^2 - ..., with
      // W h ~ 98 N m, and the friction row is its like in Fx / W.
      const std::string name = p.inequality_name(r, x);
      const bool squared = name.find("|T") != std::string::npos ||
                           name.find("CoP within") != std::string::npos ||
                           name.find("mu Fy") != std::string::npos;
      const double scale = squared ? 10.0 : 1.0;
      check(e.inequality_jacobian[r * n + j], plus.inequality[r], minus.inequality[r], scale, name);
    }
  }
}

TEST(FirstStepProblem, GradientsMatchFiniteDifferencesForTheSpecProblem) {
  const FirstStepProblem p(FiveLinkModel(), FirstStepDefinition{});
  expect_gradients_match(p, near_nominal(p, 41));
}

TEST(FirstStepProblem, GradientsMatchFiniteDifferencesForEveryVariant) {
  FirstStepDefinition d;
  d.intervals = 20;  // smaller, for speed; the code path is the same
  d.index = PerformanceIndex::absolute_work_per_distance;
  d.touchdown = Touchdown::vertical_velocity;
  d.hip = HipCondition::velocity_vector;
  d.clearance = Clearance::ankle_and_toe;
  d.constraint_refinement = 3;
  expect_gradients_match(FirstStepProblem(FiveLinkModel(), d),
                         near_nominal(FirstStepProblem(FiveLinkModel(), d), 42));
  d.index = PerformanceIndex::torque_squared;
  d.touchdown = Touchdown::none;
  d.fixed_duration = 0.7;
  const FirstStepProblem fixed(FiveLinkModel(), d);
  EXPECT_EQ(fixed.dimension(), 32u);  // no tf
  expect_gradients_match(fixed, near_nominal(fixed, 43));
}

TEST(FirstStepProblem, GradientsMatchFiniteDifferencesForTheContinuation) {
  FirstStepDefinition d;
  d.intervals = 20;
  d.steady_steps = 3;
  d.hip_height_bound = HipHeightBound::path;
  d.zero_initial_accelerations = true;
  for (SteadySpeed speed : {SteadySpeed::mean, SteadySpeed::least_squares}) {
    for (PerformanceIndex index : {PerformanceIndex::torque_squared_per_distance,
                                   PerformanceIndex::torque_squared_per_duration,
                                   PerformanceIndex::torque_squared_per_step_length,
                                   PerformanceIndex::absolute_work_per_distance}) {
      d.steady_speed = speed;
      d.index = index;
      const FirstStepProblem p(FiveLinkModel(), d);
      SCOPED_TRACE(steady_speed_name(speed) + " " + performance_index_name(index));
      expect_gradients_match(p, near_nominal(p, 45));
    }
  }
}

// The physiological bounds' rows (torque limits at both ends and at the
// constraint points between nodes, the swing foot's height, the thigh's
// range), in the first step with free and fixed tf and in the steady step.
TEST(FirstStepProblem, GradientsMatchFiniteDifferencesForThePhysiologicalBounds) {
  FirstStepDefinition d;
  d.intervals = 20;
  d.constraint_refinement = 3;
  d.clearance = Clearance::ankle_and_toe;
  d.torque_limits = TorqueLimits{Vector5(3.5, 3.0, 2.0, 1.2, 3.0), true};
  d.max_foot_height = 0.3;
  d.swing_thigh_range = Range{60 * kRadPerDeg, 140 * kRadPerDeg};
  const FirstStepProblem p(FiveLinkModel(), d);
  // 3 + toe + 2 foot heights + 2 thigh rows at 59 points, 5 torques at 61.
  EXPECT_EQ(p.inequality_count(), 8u * 59 + 5 * 61 + 3 + 1);
  expect_gradients_match(p, near_nominal(p, 46));
  d.fixed_duration = 0.7;
  d.swing_thigh_range = Range{-std::numeric_limits<double>::infinity(), 140 * kRadPerDeg};
  const FirstStepProblem fixed(FiveLinkModel(), d);
  expect_gradients_match(fixed, near_nominal(fixed, 47));
  d.fixed_duration.reset();
  d.constraint_refinement = 1;
  d.steady_steps = 1;
  const FirstStepProblem periodic(FiveLinkModel(), d);
  expect_gradients_match(periodic, near_nominal(periodic, 48));
}

// The stance foot's contact rows (docs/optimizer.md, "Ground contact"): the
// reaction's partials through the dynamics and T1's, at the constraint
// points between nodes and both ends, with and without torque limits, free
// and fixed tf, and in the steady step.
TEST(FirstStepProblem, GradientsMatchFiniteDifferencesForTheContactRows) {
  FirstStepDefinition d;
  d.intervals = 20;
  d.constraint_refinement = 3;
  d.contact = ContactBounds{};
  const FirstStepProblem contact(FiveLinkModel(), d);
  // 3 path rows at 59 points, 3 contact rows at 61, 3 at tf (knees, hip travel).
  EXPECT_EQ(contact.inequality_count(), 3u * 59 + 3 * 61 + 3);
  expect_gradients_match(contact, near_nominal(contact, 49));
  d.torque_limits = TorqueLimits{Vector5(3.5, 3.0, 2.0, 1.2, 3.0), true};
  const FirstStepProblem both(FiveLinkModel(), d);
  EXPECT_EQ(both.inequality_count(), 3u * 59 + 8 * 61 + 3);
  expect_gradients_match(both, near_nominal(both, 50));
  d.fixed_duration = 0.7;
  const FirstStepProblem fixed(FiveLinkModel(), d);
  expect_gradients_match(fixed, near_nominal(fixed, 51));
  d.fixed_duration.reset();
  d.constraint_refinement = 1;
  d.steady_steps = 1;
  const FirstStepProblem periodic(FiveLinkModel(), d);
  expect_gradients_match(periodic, near_nominal(periodic, 52));
}

// An optimizer asks for values with gradients (SLSQP) or without (the
// simplex); the two are separate arithmetic (inverse_dynamics() against the
// generalized forces of inverse_dynamics_derivatives() mapped to joints, and
// the index's value alone against its value with partials), so they agree to
// rounding, not bit for bit. T sums gravity moments up to ~750 N m into
// values ~10 times smaller, so each T carries ~10^2 eps relative; the
// tolerance is 10^4 eps relative on the cost and 10^4 eps on a row (rows are
// O(1): angles, heights in m, (T/limit)^2 - 1). Every named reading, and the
// work index.
TEST(FirstStepProblem, ValuesWithoutGradientsAreTheValuesWithThemToRounding) {
  std::vector<FirstStepDefinition> definitions;
  for (const ProblemPreset& preset : problem_presets()) definitions.push_back(preset.definition());
  FirstStepDefinition work;
  work.index = PerformanceIndex::absolute_work_per_distance;
  definitions.push_back(work);
  const double tolerance = 1e4 * std::numeric_limits<double>::epsilon();
  std::uint64_t seed = 50;
  for (const FirstStepDefinition& d : definitions) {
    const FirstStepProblem p(FiveLinkModel(), d);
    const std::vector<double> x = near_nominal(p, seed++);
    NlpEvaluation with, without;
    p.evaluate(x, true, with);
    p.evaluate(x, false, without);
    EXPECT_NEAR(without.cost, with.cost, tolerance * std::abs(with.cost));
    ASSERT_EQ(without.equality.size(), with.equality.size());
    for (std::size_t r = 0; r < with.equality.size(); ++r) {
      EXPECT_NEAR(without.equality[r], with.equality[r], tolerance) << p.equality_names()[r];
    }
    ASSERT_EQ(without.inequality.size(), with.inequality.size());
    for (std::size_t r = 0; r < with.inequality.size(); ++r) {
      EXPECT_NEAR(without.inequality[r], with.inequality[r], tolerance) << p.inequality_name(r, x);
    }
  }
}

TEST(FirstStepProblem, ContinuationVariablesAndConstraints) {
  FirstStepDefinition d;
  d.steady_steps = 1;
  d.zero_initial_accelerations = true;
  d.hip_height_bound = HipHeightBound::touchdown;
  const FirstStepProblem p(FiveLinkModel(), d);
  // First step without thdd(0): 4 * (3 + 4) + tf; steady step: per joint
  // thdd(0), thdd(T), 2K Fourier, then its duration.
  EXPECT_EQ(p.dimension(), 4u * 7 + 1 + 4 * (2 + 4) + 1);
  EXPECT_EQ(p.variable_names().front(), "th1(tf)");
  EXPECT_EQ(p.variable_names()[29], "s:thdd1(0)");
  EXPECT_EQ(p.variable_names().back(), "s:T");
  EXPECT_EQ(p.equality_names().back(), "steady step length - v T");
  // Both steps' path points, the knees and the hip height at tf, the hip travel.
  EXPECT_EQ(p.inequality_count(), 3u * 99 + 3 + 3 * 99 + 1);
  EXPECT_EQ(p.inequality_name(3 * 99 + 2, p.nominal_start()), "hip height >= minimum at tf");
  EXPECT_EQ(p.inequality_name(3 * 99 + 3 + 2, p.nominal_start()).substr(0, 27),
            "steady step: Y1 >= 0 at t =");
}

TEST(FirstStepProblem, ContinuationCostIsEnergyOverDistanceOfAllSteps) {
  // (E_1 + n E_s) / (d_1 + n d_s), each E by Simpson's rule on its own
  // motion evaluated point by point; the steady step's hip travel is the
  // step length (it goes from the swapped touchdown state to the touchdown state).
  FirstStepDefinition d;
  d.steady_steps = 3;
  const FirstStepProblem p(FiveLinkModel(), d);
  const std::vector<double> x = near_nominal(p, 46);
  const auto energy = [&](const PlannedMotion& motion) {
    std::vector<double> integrand;
    for (const KinematicSample& s : motion.sample(d.intervals + 1)) {
      integrand.push_back(inverse_dynamics(p.model(), s.q, s.qd, s.qdd).squaredNorm());
    }
    return simpson_integral(integrand, motion.duration());
  };
  const ModelParameters& m = p.model().parameters();
  const KinematicSample end = p.motion(x).at(p.duration(x));
  const double d1 = m.L1 * std::cos(end.q(kLink1)) + m.L2 * std::cos(end.q(kLink2));
  const double step = d1 - m.L3 * std::cos(end.q(kLink3)) - m.L4 * std::cos(end.q(kLink4));
  const double expected = (energy(p.motion(x)) + 3 * energy(p.steady_motion(x))) / (d1 + 3 * step);
  NlpEvaluation e;
  p.evaluate(x, false, e);
  EXPECT_NEAR(e.cost, expected, 1e-10 * expected);
  EXPECT_NEAR(e.equality.back(), step - d.speed * p.steady_duration(x), 1e-14);
}

TEST(FirstStepProblem, ZeroSteadyStepsIsTheFirstStepProblem) {
  // Continuation settings without steady steps change nothing: the same
  // variables, constraints and values, bit for bit.
  FirstStepDefinition d;
  d.steady_speed = SteadySpeed::least_squares;
  d.steady_speed_weight = 123;
  const FirstStepProblem spec(FiveLinkModel(), FirstStepDefinition{});
  const FirstStepProblem none(FiveLinkModel(), d);
  EXPECT_EQ(none.variable_names(), spec.variable_names());
  EXPECT_EQ(none.equality_names(), spec.equality_names());
  const std::vector<double> x = near_nominal(spec, 47);
  NlpEvaluation a, b;
  spec.evaluate(x, true, a);
  none.evaluate(x, true, b);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.cost_gradient, b.cost_gradient);
  EXPECT_EQ(a.inequality, b.inequality);
  EXPECT_EQ(a.equality_jacobian, b.equality_jacobian);
  // And so the same optimum, bit for bit, from the same start.
  MultiStartSettings one;
  one.starts = 1;
  const FirstStepSolution from_spec = solve_first_step(spec, SolverOptions{}, one);
  const FirstStepSolution from_none = solve_first_step(none, SolverOptions{}, one);
  EXPECT_EQ(from_spec.search.best.x, from_none.search.best.x);
  EXPECT_EQ(from_spec.search.best.cost, from_none.search.best.cost);
}

TEST(FirstStepProblem, RefusesAContinuationTheSwapCannotDescribe) {
  FirstStepDefinition d;
  d.steady_steps = 1;
  ModelParameters m;
  m.M1 = 5;
  EXPECT_NE(test::error_of([&] { FirstStepProblem(FiveLinkModel(m), d); }).find("model.M1"),
            std::string::npos);
  d.touchdown = Touchdown::vertical_velocity;
  EXPECT_NE(test::error_of([&] { FirstStepProblem(FiveLinkModel(), d); }).find("ankle_velocity"),
            std::string::npos);
}

TEST(FirstStepProblem, DecisionVectorAndConstraintCounts) {
  const FirstStepProblem p(FiveLinkModel(), FirstStepDefinition{});
  // Per joint th1..th4: thdd(0), th(tf), thd(tf), thdd(tf), 2K Fourier; then tf.
  EXPECT_EQ(p.dimension(), 4u * (4 + 2 * 2) + 1);
  EXPECT_EQ(p.variable_names().front(), "thdd1(0)");
  EXPECT_EQ(p.variable_names()[1], "th1(tf)");
  EXPECT_EQ(p.variable_names()[4], "a1,1");
  EXPECT_EQ(p.variable_names().back(), "tf");
  // Y1(tf), ankle velocity (x, y), hip speed.
  EXPECT_EQ(p.equality_count(), 4u);
  // th2 >= th1, th3 >= th4, Y1 >= 0 at the 99 interior nodes; the two knee
  // constraints at tf; the hip travel.
  EXPECT_EQ(p.inequality_count(), 3u * 99 + 2 + 1);
  EXPECT_EQ(p.inequality_name(0, p.nominal_start()), "th2 >= th1 at t = 0.006 s");
  EXPECT_EQ(p.inequality_name(3 * 99 + 1, p.nominal_start()), "th3 >= th4 at tf");
  EXPECT_EQ(p.inequality_name(3 * 99 + 2, p.nominal_start()),
            "hip travel X1(tf) >= min-hip-travel");
}

TEST(FirstStepProblem, CostIsSimpsonsRuleOnTheExactPlan) {
  // The evaluation's fast node arithmetic against the plan evaluated
  // point by point through QuinticFourier, the model and simpson_integral.
  FirstStepDefinition d;
  for (PerformanceIndex index :
       {PerformanceIndex::torque_squared, PerformanceIndex::torque_squared_per_distance}) {
    d.index = index;
    const FirstStepProblem p(FiveLinkModel(), d);
    const std::vector<double> x = near_nominal(p, 44);
    const PlannedMotion motion = p.motion(x);
    std::vector<double> integrand;
    for (const KinematicSample& s : motion.sample(d.intervals + 1)) {
      integrand.push_back(inverse_dynamics(p.model(), s.q, s.qd, s.qdd).squaredNorm());
    }
    double expected = simpson_integral(integrand, motion.duration());
    if (index == PerformanceIndex::torque_squared_per_distance) {
      const KinematicSample end = motion.at(motion.duration());
      const ModelParameters& m = p.model().parameters();
      expected /= m.L1 * std::cos(end.q(kLink1)) + m.L2 * std::cos(end.q(kLink2));
    }
    NlpEvaluation e;
    p.evaluate(x, false, e);
    EXPECT_NEAR(e.cost, expected, 1e-10 * expected);
  }
}

TEST(FirstStepProblem, NominalStartTouchesDownAtTheSpeed) {
  const FirstStepProblem p(FiveLinkModel(), FirstStepDefinition{});
  NlpEvaluation e;
  p.evaluate(p.nominal_start(), false, e);
  EXPECT_NEAR(e.equality[0], 0.0, 1e-12);  // Y1(tf): mirrored straight legs
  EXPECT_NEAR(e.equality[3], 0.0, 1e-12);  // hip vx = v
}

TEST(FirstStepProblem, RefusesAnUnsolvableDefinition) {
  const auto message = [](FirstStepDefinition d, ModelParameters m = {}) {
    return test::error_of([&] { FirstStepProblem(FiveLinkModel(m), d); });
  };
  FirstStepDefinition d;
  d.intervals = 7;
  EXPECT_EQ(message(d), "intervals N must be even and at least 2 (Simpson's rule)");
  d = {};
  d.speed = -1;
  EXPECT_EQ(message(d), "speed must be a positive number (m/s)");
  d = {};
  d.bounds.fourier = {1, -1};
  EXPECT_EQ(message(d), "Fourier coefficient bounds: lower bound must not exceed upper bound");
  d = {};
  d.torque_limits = TorqueLimits{Vector5(1, 1, 0, 1, 1), true};
  EXPECT_EQ(message(d), "torque limits must be positive and finite (N m or N m/kg)");
  d = {};
  d.max_foot_height = -0.1;
  EXPECT_EQ(message(d), "max-foot-height must be a positive height (m)");
  d = {};
  d.swing_thigh_range = Range{2, 1};
  EXPECT_EQ(message(d),
            "swing thigh range: needs LOWER < UPPER, at least one of them finite (deg)");
  ModelParameters m;
  m.L3 = 0.45;
  EXPECT_NE(message({}, m).find("model.L1 + model.L2 = model.L3 + model.L4"), std::string::npos);
}

TEST(FirstStepProblem, VariantNamesRoundTrip) {
  for (const char* n :
       {"torque_squared_per_distance", "torque_squared", "absolute_work_per_distance"}) {
    EXPECT_EQ(performance_index_name(parse_performance_index(n)), n);
  }
  for (const char* n : {"ankle_velocity", "vertical_velocity", "none"}) {
    EXPECT_EQ(touchdown_name(parse_touchdown(n)), n);
  }
  EXPECT_EQ(hip_condition_name(parse_hip_condition("velocity_vector")), "velocity_vector");
  EXPECT_EQ(clearance_name(parse_clearance("ankle_and_toe")), "ankle_and_toe");
  for (const char* n : {"torque_squared_per_duration", "torque_squared_per_step_length"}) {
    EXPECT_EQ(performance_index_name(parse_performance_index(n)), n);
  }
  EXPECT_EQ(steady_speed_name(parse_steady_speed("least_squares")), "least_squares");
  EXPECT_EQ(hip_height_bound_name(parse_hip_height_bound("path")), "path");
  EXPECT_EQ(
      test::error_of([] { parse_touchdown("heel"); }),
      "unknown touchdown condition 'heel' (choices: ankle_velocity, vertical_velocity, none)");
}

}  // namespace
}  // namespace gaitlab
