#include "optim/first_step_solution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "model/kinematics.hpp"
#include "optim/starts.hpp"

namespace gaitlab {
namespace {

void track_minimum(PathMargin& m, double value, double t) {
  if (value < m.minimum) {
    m.minimum = value;
    m.time = t;
  }
}

}  // namespace

FirstStepReport describe(const FirstStepProblem& problem, std::span<const double> x,
                         int fine_points) {
  const FiveLinkModel& model = problem.model();
  const PlannedMotion motion = problem.motion(x);
  const Trajectory plan = planned_trajectory(problem, x, fine_points);
  FirstStepReport r;
  r.fine_points = fine_points;
  r.duration = motion.duration();
  NlpEvaluation e;
  problem.evaluate(x, false, e);
  r.cost = e.cost;
  for (std::size_t i = 0; i < e.equality.size(); ++i) {
    r.terminal_residuals.emplace_back(problem.equality_names()[i], e.equality[i]);
  }

  const GaitMeasures start = gait_measures(model, plan.front().q);
  const GaitMeasures end = gait_measures(model, plan.back().q);
  r.step_length = end.X2;
  r.hip_travel = end.X1 - start.X1;

  constexpr double inf = std::numeric_limits<double>::infinity();
  r.lowest_hip = r.stance_knee = r.swing_knee = r.ankle_clearance = r.toe_clearance = {inf, 0};
  std::vector<Landmarks> points;
  for (const TrajectorySample& s : plan) points.push_back(landmark_positions(model, s.q));
  double knee_curvature = 0, clearance_curvature = 0;
  int straight = 0;
  const double h = r.duration / (fine_points - 1);
  for (int i = 0; i < fine_points; ++i) {
    const TrajectorySample& s = plan[i];
    for (Eigen::Index j = 0; j < 5; ++j) {
      if (std::abs(s.torque(j)) > r.peak_torque[j].magnitude) {
        r.peak_torque[j] = {std::abs(s.torque(j)), s.t};
      }
    }
    const Landmarks& p = points[i];
    track_minimum(r.lowest_hip, p.hip.y(), s.t);
    if (std::abs(s.q(kLink2) - s.q(kLink1)) < kRadPerDeg) ++straight;
    // The path constraints hold on 0 < t < tf, so by continuity at tf too;
    // at t = 0 they hold by construction (upright, both feet at the origin).
    if (i == 0) continue;
    track_minimum(r.stance_knee, s.q(kLink2) - s.q(kLink1), s.t);
    track_minimum(r.swing_knee, s.q(kLink3) - s.q(kLink4), s.t);
    track_minimum(r.ankle_clearance, p.swing_ankle.y(), s.t);
    track_minimum(r.toe_clearance, p.swing_toe.y(), s.t);
    if (i == fine_points - 1) continue;
    // The knee quantities' second derivatives are exact (qdd); the ankle
    // height's by a central difference on the fine grid.
    knee_curvature = std::max({knee_curvature, std::abs(s.qdd(kLink2) - s.qdd(kLink1)),
                               std::abs(s.qdd(kLink3) - s.qdd(kLink4))});
    const double Y1_second =
        (points[i + 1].swing_ankle.y() - 2 * p.swing_ankle.y() + points[i - 1].swing_ankle.y()) /
        (h * h);
    clearance_curvature = std::max(clearance_curvature, std::abs(Y1_second));
  }
  r.straight_stance_knee_fraction = static_cast<double>(straight) / fine_points;
  const FirstStepDefinition& d = problem.definition();
  const double node_spacing = r.duration / (d.intervals * d.constraint_refinement);
  r.interpolation_bound_knee = node_spacing * node_spacing / 8 * knee_curvature;
  r.interpolation_bound_clearance = node_spacing * node_spacing / 8 * clearance_curvature;

  for (std::size_t i = 0; i < x.size(); ++i) {
    const double lo = problem.lower_bounds()[i], hi = problem.upper_bounds()[i];
    const double near = 1e-6 * std::max(hi - lo, 1e-12);
    if (x[i] - lo <= near)
      r.active_bounds.push_back({problem.variable_names()[i], x[i], true});
    else if (hi - x[i] <= near)
      r.active_bounds.push_back({problem.variable_names()[i], x[i], false});
  }
  return r;
}

FirstStepSolution solve_first_step(const FirstStepProblem& problem, const SolverOptions& solver,
                                   const MultiStartSettings& settings) {
  if (settings.starts < 1) throw std::invalid_argument("starts must be at least 1");
  const std::vector<std::vector<double>> starts = perturbed_starts(
      problem, problem.nominal_start(), settings.starts, settings.spread, settings.seed);
  FirstStepSolution s;
  s.search = solve_multistart(problem, starts, solver, settings.threads);
  s.report = describe(problem, s.search.best.x);
  return s;
}

std::string worst_violation(const FirstStepProblem& problem, std::span<const double> x) {
  NlpEvaluation e;
  problem.evaluate(x, false, e);
  double worst = problem.constraint_tolerance();
  std::string what;
  for (std::size_t i = 0; i < e.equality.size(); ++i) {
    if (std::abs(e.equality[i]) > worst) {
      worst = std::abs(e.equality[i]);
      what = problem.equality_names()[i] + " = " + std::to_string(e.equality[i]) + " (should be 0)";
    }
  }
  for (std::size_t i = 0; i < e.inequality.size(); ++i) {
    if (e.inequality[i] > worst) {
      worst = e.inequality[i];
      what = problem.inequality_name(i, x) + " violated by " + std::to_string(e.inequality[i]);
    }
  }
  return what;
}

Trajectory planned_trajectory(const FirstStepProblem& problem, std::span<const double> x,
                              int points) {
  return with_inverse_dynamics_torques(problem.model(), problem.motion(x).sample(points));
}

}  // namespace gaitlab
