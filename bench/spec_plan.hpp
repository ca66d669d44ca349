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

// The default reading's optimum at its own speed (what `make demo` and the
// studies run on: physiological at 1.8 m/s, the foot on the ground), for
// the linear theory's and the contact events' rows.
inline const PlannedMotion& default_plan() {
  static const PlannedMotion motion = [] {
    const FirstStepProblem problem(FiveLinkModel(), problem_preset(kDefaultProblem));
    return problem.motion(
        solve_first_step(problem, SolverOptions{}, MultiStartSettings{}).search.best.x);
  }();
  return motion;
}

}  // namespace gaitlab::bench
