// The default reading's optimum at 2.3 m/s (what `gaitlab optimize` solves
// and `make demo` replays), solved once per test binary.
#pragma once

#include "optim/first_step_problem.hpp"
#include "optim/first_step_solution.hpp"
#include "optim/problem_presets.hpp"

namespace gaitlab::test {

inline const PlannedMotion& default_plan() {
  static const PlannedMotion plan = [] {
    FirstStepDefinition d = problem_preset(kDefaultProblem);
    d.speed = 2.3;
    const FirstStepProblem problem(FiveLinkModel(), d);
    const FirstStepSolution s = solve_first_step(problem, SolverOptions{}, MultiStartSettings{});
    return problem.motion(s.search.best.x);
  }();
  return plan;
}

}  // namespace gaitlab::test
