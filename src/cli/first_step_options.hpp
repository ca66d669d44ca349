// Command-line options of the first-step problem and its solver, shared by
// `gaitlab optimize` and `gaitlab sweep`, and their conversion to the
// library's settings.
#pragma once

#include <filesystem>

#include "cli/command.hpp"
#include "io/json_file.hpp"
#include "optim/first_step_solution.hpp"

namespace gaitlab::cli {

po::options_description first_step_problem_options();
po::options_description solver_options();

// Throw std::invalid_argument naming the option for a value out of range.
FirstStepDefinition first_step_definition_from(const po::variables_map& vm);
SolverOptions solver_options_from(const po::variables_map& vm);
MultiStartSettings multistart_settings_from(const po::variables_map& vm);

// "a:b" -> {a, b}; "a:b:c" -> a, a + c, ... <= b (for --speeds).
Range parse_range(const std::string& text, const std::string& option);
std::vector<double> parse_steps(const std::string& text, const std::string& option);

// Every option's resolved value, for the "config" record of result files.
Json options_json(const po::variables_map& vm);

// DIR/trajectory.csv (the plan at `samples` times, schema + X1, X2, Y1, Ytoe)
// and DIR/summary.json (the version, `config`, the solve; see
// docs/optimizer.md) of a first-step solve.
void write_first_step_outputs(const std::filesystem::path& out, const FirstStepProblem& problem,
                              const FirstStepSolution& solution, const SolverOptions& solver,
                              const MultiStartSettings& starts, double seconds, Json config,
                              int samples = 201);

// Exit status 3: the optimizer's best point violates a constraint.
inline constexpr int kExitInfeasible = 3;

}  // namespace gaitlab::cli
