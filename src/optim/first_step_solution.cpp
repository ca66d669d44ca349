#include "optim/first_step_solution.hpp"

#include <algorithm>
#include <cmath>
#include <future>
#include <limits>
#include <numbers>

#include "model/ground_reaction.hpp"
#include "model/kinematics.hpp"
#include "model/leg_swap.hpp"
#include "optim/starts.hpp"

namespace gaitlab {
namespace {

void track_minimum(PathMargin& m, double value, double t) {
  if (value < m.minimum) {
    m.minimum = value;
    m.time = t;
  }
}

void track_maximum(PathMargin& m, double value, double t) {
  if (value > m.minimum) {
    m.minimum = value;
    m.time = t;
  }
}

StepReport describe_step(const FiveLinkModel& model, const Trajectory& plan, double speed) {
  StepReport r;
  constexpr double inf = std::numeric_limits<double>::infinity();
  r.lowest_hip = r.stance_knee = r.swing_knee = r.ankle_clearance = r.toe_clearance = {inf, 0};
  r.highest_ankle = r.highest_toe = r.thigh_highest = {-inf, 0};
  r.thigh_lowest = {inf, 0};
  ContactReport& c = r.contact;
  c.least_normal_force = c.rearmost_pressure = {inf, 0};
  c.peak_normal_force = c.foremost_pressure = c.peak_friction = {-inf, 0};
  const FootGeometry foot = stance_foot(model.parameters());
  int outside = 0;
  const double t0 = plan.front().t;
  r.duration = plan.back().t - t0;
  const GaitMeasures start = gait_measures(model, plan.front().q);
  const GaitMeasures end = gait_measures(model, plan.back().q);
  r.step_length = end.X2;
  r.hip_travel = end.X1 - start.X1;
  r.mean_hip_speed = r.hip_travel / r.duration;
  const ChainPoint hip = hip_point(model);
  double squared_speed_error = 0;
  const int n = static_cast<int>(plan.size());
  for (int i = 0; i < n; ++i) {
    const TrajectorySample& s = plan[i];
    const double t = s.t - t0;
    for (Eigen::Index j = 0; j < 5; ++j) {
      if (std::abs(s.torque(j)) > r.peak_torque[j].magnitude) {
        r.peak_torque[j] = {std::abs(s.torque(j)), t};
      }
    }
    const Landmarks p = landmark_positions(model, s.q);
    track_minimum(r.lowest_hip, p.hip.y(), t);
    track_maximum(r.highest_ankle, p.swing_ankle.y(), t);
    track_maximum(r.highest_toe, p.swing_toe.y(), t);
    track_maximum(r.thigh_highest, s.q(kLink3), t);
    track_minimum(r.thigh_lowest, s.q(kLink3), t);
    const double speed_error = (jacobian(hip, s.q) * s.qd).x() - speed;
    squared_speed_error += speed_error * speed_error;
    const FootLoad load = stance_foot_load(model, link_trig(s.q), s.qd, s.qdd, s.torque(kLink1));
    const double Fy = load.force.y(), cop = load.centre_of_pressure();
    track_minimum(c.least_normal_force, Fy, t);
    track_maximum(c.peak_normal_force, Fy, t);
    if (Fy > 0) {
      track_minimum(c.rearmost_pressure, cop, t);
      track_maximum(c.foremost_pressure, cop, t);
      track_maximum(c.peak_friction, load.friction_needed(), t);
    }
    if (!(Fy > 0 && cop >= -foot.heel - kPressureSlack && cop <= foot.toe + kPressureSlack))
      ++outside;
    // The path constraints hold on 0 < t < T, so by continuity at T too; at
    // t = 0 they hold by construction (the start state is a touchdown state
    // or upright rest).
    if (i == 0) continue;
    track_minimum(r.stance_knee, s.q(kLink2) - s.q(kLink1), t);
    track_minimum(r.swing_knee, s.q(kLink3) - s.q(kLink4), t);
    track_minimum(r.ankle_clearance, p.swing_ankle.y(), t);
    track_minimum(r.toe_clearance, p.swing_toe.y(), t);
  }
  r.hip_speed_rms_error = std::sqrt(squared_speed_error / n);
  c.outside_foot_fraction = static_cast<double>(outside) / n;
  return r;
}

}  // namespace

FirstStepReport describe(const FirstStepProblem& problem, std::span<const double> x,
                         int fine_points) {
  const FiveLinkModel& model = problem.model();
  const PlannedMotion motion = problem.motion(x);
  const Trajectory plan = planned_trajectory(problem, x, fine_points);
  const double speed = problem.definition().speed;
  FirstStepReport r;
  r.fine_points = fine_points;
  r.duration = motion.duration();
  NlpEvaluation e;
  problem.evaluate(x, false, e);
  r.cost = e.cost;
  for (std::size_t i = 0; i < e.equality.size(); ++i) {
    r.terminal_residuals.emplace_back(problem.equality_names()[i], e.equality[i]);
  }

  StepReport first = describe_step(model, plan, speed);
  first.energy = problem.first_step_breakdown(x).energy;
  r.step_length = first.step_length;
  r.hip_travel = first.hip_travel;
  r.lowest_hip = first.lowest_hip;
  r.peak_torque = first.peak_torque;
  r.stance_knee = first.stance_knee;
  r.swing_knee = first.swing_knee;
  r.ankle_clearance = first.ankle_clearance;
  r.toe_clearance = first.toe_clearance;
  r.highest_ankle = first.highest_ankle;
  r.highest_toe = first.highest_toe;
  r.thigh_lowest = first.thigh_lowest;
  r.thigh_highest = first.thigh_highest;
  r.contact = first.contact;
  r.steps.push_back(first);

  double knee_curvature = 0, clearance_curvature = 0;
  int straight = 0;
  const double h = r.duration / (fine_points - 1);
  std::vector<double> Y1(fine_points);
  for (int i = 0; i < fine_points; ++i)
    Y1[i] = landmark_positions(model, plan[i].q).swing_ankle.y();
  for (int i = 0; i < fine_points; ++i) {
    const TrajectorySample& s = plan[i];
    if (std::abs(s.q(kLink2) - s.q(kLink1)) < kRadPerDeg) ++straight;
    if (i == 0 || i == fine_points - 1) continue;
    // The knee quantities' second derivatives are exact (qdd); the ankle
    // height's by a central difference on the fine grid.
    knee_curvature = std::max({knee_curvature, std::abs(s.qdd(kLink2) - s.qdd(kLink1)),
                               std::abs(s.qdd(kLink3) - s.qdd(kLink4))});
    clearance_curvature =
        std::max(clearance_curvature, std::abs((Y1[i + 1] - 2 * Y1[i] + Y1[i - 1]) / (h * h)));
  }
  r.straight_stance_knee_fraction = static_cast<double>(straight) / fine_points;
  const FirstStepDefinition& d = problem.definition();
  const double node_spacing = r.duration / (d.intervals * d.constraint_refinement);
  r.interpolation_bound_knee = node_spacing * node_spacing / 8 * knee_curvature;
  r.interpolation_bound_clearance = node_spacing * node_spacing / 8 * clearance_curvature;

  if (problem.has_steady_step()) {
    const PlannedMotion steady = problem.steady_motion(x);
    StepReport s = describe_step(
        model, with_inverse_dynamics_torques(model, steady.sample(fine_points)), speed);
    s.energy = problem.steady_step_breakdown(x).energy;
    r.steps.push_back(s);
    const KinematicSample touchdown = motion.at(motion.duration());
    const KinematicSample begin = steady.at(0.0), finish = steady.at(steady.duration());
    r.periodicity_error = std::max({(begin.q - swap_legs(touchdown.q)).cwiseAbs().maxCoeff(),
                                    (begin.qd - swap_legs(touchdown.qd)).cwiseAbs().maxCoeff(),
                                    (finish.q - touchdown.q).cwiseAbs().maxCoeff(),
                                    (finish.qd - touchdown.qd).cwiseAbs().maxCoeff()});
  }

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

MultiStartResult torque_limit_continuation(const FirstStepProblem& problem,
                                           const std::vector<double>& start,
                                           const SolverOptions& solver) {
  const FirstStepDefinition& d = problem.definition();
  const Vector5 limit = torque_limits_in_newton_metres(*d.torque_limits, problem.model());
  const Trajectory plan = planned_trajectory(problem, start, 401);
  double excess = 1;  // the largest |T_j| / limit_j along the start
  for (const TrajectorySample& k : plan) {
    excess = std::max(excess, k.torque.cwiseAbs().cwiseQuotient(limit).maxCoeff());
  }
  std::vector<double> x = start;
  SolveResult last;
  long evaluations = 0;
  double seconds = 0;
  for (int k = 1; k <= kContinuationSteps; ++k) {
    FirstStepDefinition step = d;
    step.torque_limits->limit *=
        std::pow(excess, 1.0 - static_cast<double>(k) / kContinuationSteps);
    last = solve(FirstStepProblem(problem.model(), step), x, solver);
    evaluations += last.evaluations;
    seconds += last.seconds;
    if (is_feasible(last.status)) x = last.x;
  }
  last.evaluations = evaluations;
  last.seconds = seconds;
  MultiStartResult r;
  r.best = last;
  r.runs = {last};
  return r;
}

FirstStepSolution solve_first_step(const FirstStepProblem& problem, const SolverOptions& solver,
                                   const MultiStartSettings& settings) {
  if (settings.starts < 1) throw std::invalid_argument("starts must be at least 1");
  const std::vector<std::vector<double>> starts = perturbed_starts(
      problem, problem.nominal_start(), settings.starts, settings.spread, settings.seed);
  FirstStepSolution s;
  if (!problem.definition().torque_limits) {
    s.search = solve_multistart(problem, starts, solver, settings.threads);
  } else {
    FirstStepDefinition unlimited = problem.definition();
    unlimited.torque_limits.reset();
    s.without_torque_limits = solve_multistart(FirstStepProblem(problem.model(), unlimited), starts,
                                               solver, settings.threads);
    const std::vector<double>& free_x = s.without_torque_limits->best.x;
    const auto continuation = [&] { return torque_limit_continuation(problem, free_x, solver); };
    // The continuation is one sequential run: beside the starts, unless
    // asked for one thread. Its result joins after them either way.
    std::future<MultiStartResult> beside;
    if (settings.threads != 1) beside = std::async(std::launch::async, continuation);
    s.search = solve_multistart(
        problem, perturbed_starts(problem, free_x, settings.starts, settings.spread, settings.seed),
        solver, settings.threads);
    merge_runs(s.search, beside.valid() ? beside.get() : continuation());
  }
  s.report = describe(problem, s.search.best.x);
  return s;
}

long total_evaluations(const FirstStepSolution& solution) {
  long n = 0;
  for (const SolveResult& run : solution.search.runs) n += run.evaluations;
  if (solution.without_torque_limits) {
    for (const SolveResult& run : solution.without_torque_limits->runs) n += run.evaluations;
  }
  return n;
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

WalkingPlan walking_plan(const FirstStepProblem& problem, std::span<const double> x, int points) {
  WalkingPlan w;
  w.samples = planned_trajectory(problem, x, points);
  w.step.assign(w.samples.size(), 0.0);
  w.stance_leg.assign(w.samples.size(), 1.0);
  w.stance_x.assign(w.samples.size(), 0.0);
  if (!problem.has_steady_step()) return w;
  const double tf = problem.duration(x);
  const double step = position(swing_ankle_point(problem.model()), w.samples.back().q).x();
  Trajectory steady =
      with_inverse_dynamics_torques(problem.model(), problem.steady_motion(x).sample(points));
  for (std::size_t i = 1; i < steady.size(); ++i) {
    steady[i].t += tf;
    w.samples.push_back(steady[i]);
    w.step.push_back(1.0);
    w.stance_leg.push_back(2.0);
    w.stance_x.push_back(step);
  }
  return w;
}

}  // namespace gaitlab
