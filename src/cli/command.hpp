// A gaitlab subcommand: its options (with defaults) and the function that
// runs it. main() owns parsing and error reporting; commands own nothing else.
#pragma once

#include <boost/program_options.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "model/five_link_model.hpp"

namespace gaitlab::cli {

namespace po = boost::program_options;

// Exit statuses shared by every command (README, "Exit status").
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // bad input, unreadable or unwritable file
inline constexpr int kExitUsage = 2;    // unknown command or option, bad option value
// 3: an optimization's best point is infeasible (cli/first_step_options.hpp)

// What every command may need beyond its own options.
struct Context {
  std::optional<std::filesystem::path> config;  // --config FILE, if given
};

struct Command {
  const char* name;
  const char* summary;
  po::options_description (*options)();
  // Returns the exit status; throws std::exception for errors (main reports them).
  int (*run)(const po::variables_map& options, const Context& context);
  // The option that takes the command's positional arguments (all of them),
  // or nullptr when it takes none: `gaitlab study FILE`, `gaitlab merge DIR...`.
  const char* positional = nullptr;
};

const std::vector<Command>& commands();

// A double option with its default shown in shortest form ("2.3", not
// Boost's "2.2999999999999998").
po::typed_value<double>* number_with_default(double value);

// The --params option shared by commands that use the model.
po::options_description model_options();
// The model from --params FILE if given, else from the [model] section of the
// --config file if it has one, else the paper's parameters.
FiveLinkModel model_from(const po::variables_map& options, const Context& context);

// Declared here, defined in one file per command.
Command inverse_command();
Command optimize_command();
Command replay_command();
Command sample_command();
Command simulate_command();
Command sweep_command();
Command study_command();
Command merge_command();
Command tables_command();
Command plot_command();
Command reproduce_command();

}  // namespace gaitlab::cli
