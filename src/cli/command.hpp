// A gaitlab subcommand: its options (with defaults) and the function that
// runs it. main() parses the options, runs the command and turns every
// error into one line and an exit status; a command maps its options onto
// the library's settings, calls one library function, writes its result
// through src/results/ and prints a summary.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/output_path.hpp"
#include "io/result_record.hpp"
#include "model/five_link_model.hpp"
#include "options/option_values.hpp"

namespace gaitlab::cli {

// Exit statuses shared by every command (README, "Exit status").
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;     // bad input or file (named), unwritable output
inline constexpr int kExitUsage = 2;       // unknown command or option, bad option value
inline constexpr int kExitInfeasible = 3;  // an optimization's best point is infeasible

// What every command may need beyond its own options.
struct Context {
  std::optional<std::filesystem::path> config;  // --config FILE, if given
  std::vector<std::string> command_line;        // as typed, argv[0] first

  // The record of a result this command writes (version, command line,
  // config file, seed, inputs); the result's writer adds its settings.
  ResultRecord record(const std::string& command, std::optional<std::uint64_t> seed = {},
                      std::vector<InputFile> inputs = {}) const;
  // The paths this run reads, the --config file among them: what its
  // output may not replace (io/output_path.hpp).
  std::vector<InputPath> reads(std::vector<InputPath> inputs,
                               const std::vector<InputFile>& files = {}) const;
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

// The --params option shared by commands that use the model.
po::options_description model_options();
// The model from --params FILE if given, else from the [model] section of the
// --config file if it has one, else the paper's parameters; and the file it
// came from, for the record's inputs.
struct ModelSource {
  FiveLinkModel model;
  std::vector<InputFile> inputs;
};
ModelSource model_from(const po::variables_map& options, const Context& context);

// Declared here, defined in one file per command.
Command export_opensim_command();
Command gain_scan_command();
Command inverse_command();
Command optimize_command();
Command replay_command();
Command sample_command();
Command sensitivity_command();
Command simulate_command();
Command sweep_command();
Command study_command();
Command merge_command();
Command tables_command();
Command plot_command();
Command reproduce_command();

}  // namespace gaitlab::cli
