// Solving the paper's first step and describing the result: the quantities a
// researcher compares with the paper's Figures 2-4 (tf, step length, peak
// torques), the constraint margins on a fine grid, and the bounds the optimum
// presses against.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "optim/first_step_problem.hpp"
#include "optim/nlopt_solver.hpp"

namespace gaitlab {

struct MultiStartSettings {
  int starts = 8;          // the nominal start plus starts - 1 perturbed ones
  double spread = 0.1;     // perturbation, fraction of each variable's range
  std::uint64_t seed = 1;  // the perturbations' seed
  unsigned threads = 0;    // 0: all cores
};

struct PeakTorque {
  double magnitude = 0;  // max |T|, N m
  double time = 0;       // s
};

// Smallest value of each path quantity over the interior of the fine grid
// (positive: satisfied), and where it occurs; for a highest point, the
// largest value (in `minimum`, the extreme).
struct PathMargin {
  double minimum = 0;
  double time = 0;
};

struct ActiveBound {
  std::string variable;
  double value;
  bool at_lower;
};

// How far, m, a centre of pressure may pass the sole's end before a report
// calls it outside: the dip between the constraint points of a plan whose
// centre of pressure rests on an edge (up to ~0.2 mm at N = 100), well
// below the few millimetres a force plate resolves.
inline constexpr double kPressureSlack = 1e-3;

// The stance foot's reaction on the fine grid (model/ground_reaction.hpp),
// whether or not the problem constrains it: what the ground must supply for
// the step, and where. Forces in N, the centre of pressure in m forward of
// the stance ankle; times from the step's start.
struct ContactReport {
  PathMargin least_normal_force;  // the least Fy
  PathMargin peak_normal_force;   // the largest Fy (in `minimum`, the extreme)
  PathMargin rearmost_pressure;   // the least x_p
  PathMargin foremost_pressure;   // the largest x_p (in `minimum`)
  PathMargin peak_friction;       // the largest |Fx| / Fy (in `minimum`)
  // Share of the fine grid's points whose centre of pressure lies outside
  // the sole by more than kPressureSlack (behind the heel or beyond the
  // toe), or whose Fy is not positive.
  double outside_foot_fraction = 0;
};

// One single-stance step of the plan on the fine grid, in its own frame.
struct StepReport {
  double duration = 0;     // s
  double step_length = 0;  // m: the feet's distance at its touchdown
  double hip_travel = 0;   // m
  double energy = 0;       // the index's integral over the step (Simpson, the NLP's nodes)
  std::array<PeakTorque, 5>
      peak_torque;  // T order (T1, T2, T3, T4, T6); times from the step's start
  PathMargin lowest_hip;
  PathMargin stance_knee, swing_knee, ankle_clearance, toe_clearance;  // interior points
  PathMargin highest_ankle, highest_toe;   // the swing foot's highest points, m
  PathMargin thigh_lowest, thigh_highest;  // the swing thigh's angle th3, rad
  double mean_hip_speed = 0;               // hip travel / duration, m/s
  double hip_speed_rms_error = 0;          // RMS of dX1/dt - v over the fine grid, m/s
  ContactReport contact;                   // the step's stance foot
};

struct FirstStepReport {
  double duration = 0;                    // tf, s
  double cost = 0;                        // J in the problem's index
  double step_length = 0;                 // X2(tf), m
  double hip_travel = 0;                  // X1(tf) - X1(0), m
  PathMargin lowest_hip;                  // the hip's height, m
  std::array<PeakTorque, 5> peak_torque;  // T order (T1, T2, T3, T4, T6)
  int fine_points = 0;
  PathMargin stance_knee;                  // th2 - th1, rad
  PathMargin swing_knee;                   // th3 - th4, rad
  PathMargin ankle_clearance;              // Y1, m
  PathMargin toe_clearance;                // swing toe height, m
  PathMargin highest_ankle, highest_toe;   // the first step's swing foot, m (extremes)
  PathMargin thigh_lowest, thigh_highest;  // its swing thigh's th3, rad (extremes)
  ContactReport contact;                   // the first step's stance foot
  // The largest violation of a path constraint between the nodes that the
  // quadrature grid allows (docs/optimizer.md): h^2/8 times the largest
  // second derivative of each path quantity on the fine grid.
  double interpolation_bound_knee = 0;       // rad
  double interpolation_bound_clearance = 0;  // m
  std::vector<std::pair<std::string, double>> terminal_residuals;
  std::vector<ActiveBound> active_bounds;  // within 1e-6 of the range
  // Fraction of the step with |th2 - th1| < 1 deg (the paper: "more than half").
  double straight_stance_knee_fraction = 0;
  // The first step, then the steady step of the periodic continuation.
  std::vector<StepReport> steps;
  // Continuation only: the largest difference, in rad and rad/s, between the
  // steady step's ends (from its motion) and the leg-swapped touchdown state
  // and the touchdown state (from the first step's motion).
  double periodicity_error = 0;
};

FirstStepReport describe(const FirstStepProblem& problem, std::span<const double> x,
                         int fine_points = 2001);

struct FirstStepSolution {
  MultiStartResult search;
  FirstStepReport report;
  // With torque limits: the first stage, the same problem without them,
  // whose optimum the starts of `search` surround.
  std::optional<MultiStartResult> without_torque_limits;
};

// The starts (nominal plus perturbed, from the seed) and the multi-start
// solve. A problem with torque limits is solved in two stages: without
// them from those starts, then with them from starts around that optimum
// (the same count, spread and seed) and along a continuation from it (one
// run more, after them). From the nominal start SLSQP rarely reaches the
// torque-limited feasible set (0 of 8 starts on the physiological
// reading); from the unlimited optimum it does (docs/optimizer.md).
FirstStepSolution solve_first_step(const FirstStepProblem& problem, const SolverOptions& solver,
                                   const MultiStartSettings& starts);
// The torque limits tightened in kContinuationSteps geometric steps from
// the largest |T_j| / limit_j along `start` (at least 1) down to the
// problem's own, each step solved from the last feasible point: one run,
// the last step's result with every step's evaluations.
inline constexpr int kContinuationSteps = 4;
MultiStartResult torque_limit_continuation(const FirstStepProblem& problem,
                                           const std::vector<double>& start,
                                           const SolverOptions& solver);

// Every start's evaluations, of both stages.
long total_evaluations(const FirstStepSolution& solution);

// The most violated constraint at x and by how much, e.g.
// "hip vx(tf) - v = -0.31"; empty when every constraint holds.
std::string worst_violation(const FirstStepProblem& problem, std::span<const double> x);

// The plan at `points` equally spaced times with inverse-dynamics torques.
Trajectory planned_trajectory(const FirstStepProblem& problem, std::span<const double> x,
                              int points);

// The first step and, for a continuation, the steady step after it, each at
// `points` equally spaced times in its own stance frame; the steady step's
// times continue from tf, without repeating the touchdown instant.
struct WalkingPlan {
  Trajectory samples;
  std::vector<double> step;        // 0 the first step, 1 the steady step
  std::vector<double> stance_leg;  // 1 the first step's stance leg, 2 the other
  std::vector<double> stance_x;    // m, the stance ankle's forward position
};
WalkingPlan walking_plan(const FirstStepProblem& problem, std::span<const double> x, int points);

}  // namespace gaitlab
