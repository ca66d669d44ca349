// The result of `gaitlab optimize` (and of each reading `gaitlab reproduce`
// solves): DIR/trajectory.csv, the plan on a uniform grid in the spec's
// schema, and DIR/summary.json, the record, the model, the step found, its
// constraint margins, the plan itself and the decision vector.
#pragma once

#include <filesystem>

#include "experiments/first_step_analysis.hpp"
#include "io/json_file.hpp"
#include "io/result_record.hpp"
#include "optim/first_step_solution.hpp"
#include "optim/plausibility.hpp"

namespace gaitlab {

Json model_json(const ModelParameters& parameters);
Json problem_json(const FirstStepDefinition& definition);
Json solver_json(const SolverOptions& solver, const MultiStartSettings& starts);
// summary.json's "plausibility": each item against its human range, the active limits.
Json plausibility_json(const Plausibility& plausibility);

// The Floquet multipliers of a periodic continuation's steady step
// (integrators/sensitivity.hpp), for summary.json's "floquet".
Json floquet_json(const FloquetResult& floquet, const IntegratorSettings& integrator);

// A solve's settings, for its record: {"problem", "solver"}.
Json first_step_settings_json(const FirstStepDefinition& definition, const SolverOptions& solver,
                              const MultiStartSettings& starts);

// What a solve found (summary.json without its record; each row of a sweep).
Json first_step_result_json(const FirstStepProblem& problem, const FirstStepSolution& solution,
                            const FirstStepAnalysis& analysis, double wall_seconds);

// DIR/trajectory.csv (the plan at `samples` times: the schema, then X1, X2,
// Y1, Ytoe, step, stance_leg, stance_x) and DIR/summary.json, whose record is
// `record` with the solve's settings.
void write_first_step_result(const std::filesystem::path& out, ResultRecord record,
                             const FirstStepProblem& problem, const FirstStepSolution& solution,
                             const FirstStepAnalysis& analysis, const SolverOptions& solver,
                             const MultiStartSettings& starts, double seconds, int samples = 201);

}  // namespace gaitlab
