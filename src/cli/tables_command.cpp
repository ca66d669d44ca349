// gaitlab tables: publication tables from result directories.
#include <cstdio>
#include <filesystem>

#include "cli/command.hpp"
#include "io/atomic_file.hpp"
#include "report/result_tables.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  po::options_description o(
      "gaitlab tables DIR...: tables from the files of sweep, optimize, replay and study runs\n"
      "(several optimize or replay directories make one comparison table each)");
  o.add_options()("dirs", po::value<std::vector<std::string>>()->required()->value_name("DIR"),
                  "result directories")("format", po::value<std::string>()->default_value("md"),
                                        "md, csv or tex (booktabs)")(
      "out", po::value<std::string>()->value_name("DIR"),
      "write one file per table, table_ID.EXT, here (default: print them)");
  return o;
}

int run(const po::variables_map& vm, const Context&) {
  std::vector<std::filesystem::path> dirs;
  for (const std::string& d : vm["dirs"].as<std::vector<std::string>>()) dirs.emplace_back(d);
  const TableFormat format = parse_table_format(vm["format"].as<std::string>());
  const std::vector<Table> tables = tables_for(dirs);
  if (!vm.count("out")) {
    for (const Table& t : tables) std::printf("%s\n", render(t, format).c_str());
    return kExitOk;
  }
  const std::filesystem::path out = vm["out"].as<std::string>();
  for (const Table& t : tables) {
    const std::filesystem::path file = out / ("table_" + t.id + "." + table_extension(format));
    const std::string text = render(t, format);
    write_file_atomically(file, [&](std::ostream& s) { s << text; });
    std::printf("tables: wrote %s\n", file.c_str());
  }
  return kExitOk;
}

}  // namespace

Command tables_command() {
  return {"tables", "publication tables (md, csv, tex) from result directories", options, run,
          "dirs"};
}

}  // namespace gaitlab::cli
