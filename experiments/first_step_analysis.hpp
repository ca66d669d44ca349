// What a first-step optimum is reported with beyond its solution
// (summary.json's "plausibility", "steady_plan" and "floquet"): how human
// it is, and for a periodic continuation its steady step and that step's
// Floquet multipliers with the leg swap (docs/sensitivity.md).
#pragma once

#include <optional>

#include "integrators/sensitivity.hpp"
#include "optim/first_step_solution.hpp"
#include "optim/plausibility.hpp"

namespace gaitlab {

struct FirstStepAnalysis {
  Plausibility plausibility;
  std::optional<PlannedMotion> steady;   // with a periodic continuation
  std::optional<FloquetResult> floquet;  // of `steady`, integrated with `floquet_integrator`
  IntegratorSettings floquet_integrator = LinearSettings{}.integrator;
};

FirstStepAnalysis analyse_first_step(const FirstStepProblem& problem,
                                     const FirstStepSolution& solution);

}  // namespace gaitlab
