// The first step over a range of speeds, as one family: each speed is solved
// from its own starts, then again from its neighbours' optima until no speed
// improves. Neighbouring speeds' optima are close, and a start from one
// finds basins that random starts at the other missed.
#pragma once

#include <vector>

#include "optim/first_step_solution.hpp"

namespace gaitlab {

struct SpeedSweepSettings {
  SolverOptions solver;
  MultiStartSettings starts;  // per speed; its thread count is ignored
  unsigned threads = 0;       // speeds in parallel (0: all cores)
  bool seed_from_neighbours = true;
  int max_passes = 0;  // 0: until no speed improves (at most one per speed)
};

struct SpeedSweepResult {
  std::vector<FirstStepSolution> solutions;  // one per problem, in order
  int neighbour_passes = 0;                  // passes that improved some speed
};

// `problems` in speed order, all with the same decision vector's names (the
// same definition but for the speed); std::invalid_argument otherwise. The
// result does not depend on the thread count: each pass starts from the
// previous pass's optima only.
SpeedSweepResult solve_speed_sweep(const std::vector<FirstStepProblem>& problems,
                                   const SpeedSweepSettings& settings);

}  // namespace gaitlab
