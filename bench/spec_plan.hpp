// The plan the direct-dynamics and study benchmarks run on: the spec's 2.3
// m/s first step (SLSQP, 8 starts), solved once per benchmark process. The
// spec's plan, not the default reading's, so that the rows stay comparable
// with earlier sessions' (docs/direct.md, docs/studies.md).
#pragma once

#include "optim/first_step_solution.hpp"
#include "optim/problem_presets.hpp"

namespace gaitlab::bench {

inline const PlannedMotion& spec_plan() {
  static const FirstStepProblem problem(FiveLinkModel(), FirstStepDefinition{});
  static const PlannedMotion motion = problem.motion(
      solve_first_step(problem, SolverOptions{}, MultiStartSettings{}).search.best.x);
  return motion;
}

}  // namespace gaitlab::bench

namespace gaitlab::bench {

// The default reading's 2.3 m/s optimum (what `make demo` and the studies
// run on), for the linear theory's rows.
inline const PlannedMotion& default_plan() {
  static const PlannedMotion motion = [] {
    FirstStepDefinition d = problem_preset(kDefaultProblem);
    d.speed = 2.3;
    const FirstStepProblem problem(FiveLinkModel(), d);
    return problem.motion(
        solve_first_step(problem, SolverOptions{}, MultiStartSettings{}).search.best.x);
  }();
  return motion;
}

}  // namespace gaitlab::bench
