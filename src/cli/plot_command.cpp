// gaitlab plot: figures from result directories, drawn with gnuplot.
#include <cstdio>
#include <filesystem>

#include "cli/command.hpp"
#include "report/figures.hpp"

namespace gaitlab::cli {
namespace {

po::options_description options() {
  po::options_description o(
      "gaitlab plot DIR...: figures (PNG, SVG; an animated GIF of a step) from optimize, replay "
      "and\n"
      "study directories; the data and gnuplot scripts stay beside them");
  o.add_options()("dirs", po::value<std::vector<std::string>>()->required()->value_name("DIR"),
                  "result directories")(
      "out", po::value<std::string>()->default_value("results/figures"), "output directory");
  return o;
}

int run(const po::variables_map& vm, const Context&) {
  std::vector<std::filesystem::path> dirs;
  for (const std::string& d : vm["dirs"].as<std::vector<std::string>>()) dirs.emplace_back(d);
  const std::filesystem::path out = vm["out"].as<std::string>();
  const std::vector<Figure> figures = write_figures(dirs, out);
  if (!gnuplot_available()) {
    std::fprintf(stderr,
                 "gaitlab plot: gnuplot not found; wrote %zu figures' data and scripts to %s "
                 "(install gnuplot-nox, then run gnuplot on each .gp there)\n",
                 figures.size(), out.c_str());
    return kExitOk;
  }
  int failed = 0;
  for (const Figure& f : figures) {
    if (draw(f)) {
      std::printf("plot: %s\n", f.outputs.front().c_str());
    } else {
      ++failed;
      std::fprintf(stderr, "gaitlab plot: gnuplot failed on %s (see %s.log)\n", f.script.c_str(),
                   (out / f.id).c_str());
    }
  }
  return failed ? kExitFailure : kExitOk;
}

}  // namespace

Command plot_command() {
  return {"plot", "figures with gnuplot: the paper's Figures 2-4, replays, study results", options,
          run, "dirs"};
}

}  // namespace gaitlab::cli
