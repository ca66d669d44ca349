// summary.json of `gaitlab optimize`: the resolved problem, the solver and its
// starts, the step found, constraint margins and the decision vector.
#pragma once

#include "io/json_file.hpp"
#include "optim/first_step_solution.hpp"

namespace gaitlab {

Json model_json(const ModelParameters& parameters);
Json problem_json(const FirstStepDefinition& definition);
Json solver_json(const SolverOptions& solver, const MultiStartSettings& starts);

// Everything above plus the result; the caller adds the version and config.
Json first_step_summary(const FirstStepProblem& problem, const FirstStepSolution& solution,
                        const SolverOptions& solver, const MultiStartSettings& starts,
                        double wall_seconds);

}  // namespace gaitlab
