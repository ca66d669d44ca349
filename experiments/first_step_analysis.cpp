#include "experiments/first_step_analysis.hpp"

namespace gaitlab {

FirstStepAnalysis analyse_first_step(const FirstStepProblem& problem,
                                     const FirstStepSolution& solution) {
  FirstStepAnalysis a;
  a.plausibility = plausibility(problem, solution.report);
  if (problem.has_steady_step()) {
    a.steady = problem.steady_motion(solution.search.best.x);
    a.floquet = floquet_multipliers(problem.model(), *a.steady, a.floquet_integrator);
  }
  return a;
}

}  // namespace gaitlab
