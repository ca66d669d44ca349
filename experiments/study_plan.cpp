#include "experiments/study_plan.hpp"

#include <chrono>
#include <stdexcept>
#include <string>

#include "optim/nlopt_solver.hpp"
#include "optim/problem_presets.hpp"
#include "util/format_double.hpp"

namespace gaitlab {

SolvedStudyPlan solve_study_plan(double speed) {
  FirstStepDefinition d = problem_preset(kDefaultProblem);
  d.speed = speed;
  SolvedStudyPlan plan{
      FirstStepProblem(FiveLinkModel(), d), {}, SolverOptions{}, MultiStartSettings{}, 0, {}};
  const auto began = std::chrono::steady_clock::now();
  plan.solution = solve_first_step(plan.problem, plan.solver, plan.starts);
  plan.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  if (!is_feasible(plan.solution.search.best.status)) {
    throw std::runtime_error("the plan for v = " + format_double(d.speed) + " m/s is infeasible: " +
                             worst_violation(plan.problem, plan.solution.search.best.x));
  }
  plan.analysis = analyse_first_step(plan.problem, plan.solution);
  return plan;
}

}  // namespace gaitlab
