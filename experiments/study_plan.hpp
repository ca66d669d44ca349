// The plan a study runs on when its file names a speed and no plan
// directory: the default problem (optim/problem_presets.hpp) solved at that
// speed with the default solver and starts. Its writer, as `gaitlab
// optimize` writes a plan, is write_study_plan (results/study_directory.hpp).
#pragma once

#include "experiments/first_step_analysis.hpp"
#include "optim/first_step_problem.hpp"
#include "optim/first_step_solution.hpp"

namespace gaitlab {

struct SolvedStudyPlan {
  FirstStepProblem problem;
  FirstStepSolution solution;
  SolverOptions solver;
  MultiStartSettings starts;
  double seconds = 0;  // the solve's wall time
  FirstStepAnalysis analysis;
};

// Throws std::runtime_error, naming the worst violation, if the solve ends
// infeasible.
SolvedStudyPlan solve_study_plan(double speed);

}  // namespace gaitlab
