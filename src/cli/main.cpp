// gaitlab: the command-line driver. Parses the global options and the
// subcommand, merges the --config file, runs the command and turns every
// error into a one-line message and an exit status: 2 for usage (an unknown
// command or option, a bad value typed on the command line), 1 for input
// (a file, or a bad value that came from the --config file, named with its
// section and key), 1 for anything else that fails.
#include <algorithm>
#include <boost/program_options.hpp>
#include <cstdio>
#include <exception>
#include <iostream>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "io/file_error.hpp"
#include "options/ini_sections.hpp"
#include "options/option_error_text.hpp"
#include "version.hpp"

namespace gaitlab::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> all{
      export_opensim_command(), gain_scan_command(),   inverse_command(),  merge_command(),
      optimize_command(),       plot_command(),        replay_command(),   reproduce_command(),
      sample_command(),         sensitivity_command(), simulate_command(), study_command(),
      sweep_command(),          tables_command()};
  return all;
}

namespace {

po::options_description global_options() {
  po::options_description o("Global options (anywhere on the line)");
  o.add_options()("help,h", "show help (after a command: that command's options)")(
      "version", "print the version")(
      "config", po::value<std::string>()->value_name("FILE"),
      "INI file: its [COMMAND] section gives any option of COMMAND; the command line wins");
  return o;
}

void print_usage(std::ostream& out) {
  out << "gaitlab " << kVersion
      << ": inverse and direct dynamics of a five-link walking model\n\n"
         "usage: gaitlab [--config FILE] COMMAND [options]\n\ncommands:\n";
  std::size_t width = 0;
  for (const Command& c : commands()) width = std::max(width, std::string(c.name).size());
  for (const Command& c : commands()) {
    out << "  " << c.name << std::string(width + 2 - std::string(c.name).size(), ' ') << c.summary
        << '\n';
  }
  out << '\n' << global_options() << "\nRun 'gaitlab COMMAND --help' for a command's options.\n";
}

const Command* find_command(const std::string& name) {
  for (const Command& c : commands()) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

int run_main(int argc, char** argv) {
  po::options_description global = global_options();
  po::options_description positional_names;
  positional_names.add_options()("command", po::value<std::string>())(
      "subargs", po::value<std::vector<std::string>>());
  po::options_description all;
  all.add(global).add(positional_names);
  po::positional_options_description positional;
  positional.add("command", 1).add("subargs", -1);

  const po::parsed_options parsed = po::command_line_parser(argc, argv)
                                        .options(all)
                                        .positional(positional)
                                        .allow_unregistered()
                                        .run();
  po::variables_map global_vm;
  po::store(parsed, global_vm);

  if (global_vm.count("version")) {
    std::cout << "gaitlab " << kVersion << '\n';
    return kExitOk;
  }
  if (!global_vm.count("command")) {
    print_usage(global_vm.count("help") ? std::cout : std::cerr);
    return global_vm.count("help") ? kExitOk : kExitUsage;
  }
  const std::string name = global_vm["command"].as<std::string>();
  const Command* command = find_command(name);
  if (!command) {
    std::string known;
    for (const Command& c : commands()) known += (known.empty() ? "" : ", ") + std::string(c.name);
    std::cerr << "gaitlab: unknown command '" << name << "' (commands: " << known << ")\n";
    return kExitUsage;
  }

  const po::options_description options = command->options();
  if (global_vm.count("help")) {
    std::cout << options << '\n';
    return kExitOk;
  }
  std::vector<std::string> rest = po::collect_unrecognized(parsed.options, po::include_positional);
  rest.erase(rest.begin());  // the command name itself

  Context context;
  if (global_vm.count("config")) context.config = global_vm["config"].as<std::string>();
  context.command_line.assign(argv, argv + argc);

  po::variables_map vm;
  std::set<std::string> typed;  // the options given on the command line
  try {
    po::positional_options_description positional;
    if (command->positional) positional.add(command->positional, -1);
    const po::parsed_options line =
        po::command_line_parser(rest).options(options).positional(positional).run();
    for (const po::option& o : line.options) typed.insert(o.string_key);
    po::store(line, vm);
  } catch (const po::error& e) {
    std::cerr << "gaitlab " << name << ": " << safe_what(e) << " (see gaitlab " << name
              << " --help)\n";
    return kExitUsage;
  }
  try {
    // The file's entries fill what the command line left (the first store wins).
    if (context.config) store_config_section(*context.config, name, options, vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "gaitlab " << name << ": " << safe_what(e) << " (see gaitlab " << name
              << " --help)\n";
    return kExitUsage;
  } catch (const FileError& e) {
    std::cerr << "gaitlab " << name << ": " << e.what() << " (see gaitlab " << name << " --help)\n";
    return kExitFailure;
  }
  try {
    return command->run(vm, context);
  } catch (const OptionError& e) {
    // A bad value: usage if typed, an error in the file if the file gave it.
    if (typed.count(e.option()) || !context.config) {
      std::cerr << "gaitlab " << name << ": " << e.what() << '\n';
      return kExitUsage;
    }
    std::string message = e.what();
    if (message.rfind("--" + e.option(), 0) == 0) message.erase(0, 2);  // a key, not an option
    std::cerr << "gaitlab " << name << ": " << context.config->string() << ": [" << name << "] "
              << message << '\n';
    return kExitFailure;
  } catch (const FileError& e) {
    std::cerr << "gaitlab " << name << ": " << e.what() << '\n';
    return kExitFailure;
  } catch (const std::invalid_argument& e) {
    // A precondition of the library on a combination of option values.
    std::cerr << "gaitlab " << name << ": " << e.what() << '\n';
    return kExitUsage;
  }
}

}  // namespace
}  // namespace gaitlab::cli

int main(int argc, char** argv) {
  namespace po = boost::program_options;
  try {
    return gaitlab::cli::run_main(argc, argv);
  } catch (const po::error& e) {
    std::cerr << "gaitlab: " << gaitlab::safe_what(e) << '\n';
    return gaitlab::cli::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "gaitlab: error: " << e.what() << '\n';
    return gaitlab::cli::kExitFailure;
  }
}
