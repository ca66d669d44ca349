// Figures from result files, drawn by gnuplot: the lab writes each figure's
// data and a script, then runs gnuplot for PNG and SVG. Without gnuplot the
// data and scripts stay, to be drawn elsewhere.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace gaitlab {

struct Figure {
  std::string id;  // file stem
  std::string title;
  std::filesystem::path script;                // ID.gp
  std::vector<std::filesystem::path> outputs;  // ID.png, ID.svg (or ID.gif)
};

// Writes the data and scripts of every figure the result directories support
// into `out`:
//   optimize: the paper's Figure 2 (angles vs t/tf), Figure 3 (multiple-
//     exposure stick figure with the ground and the swing foot's path),
//     Figure 4 (torques vs t/tf), and an animated GIF of the step;
//   replay: the plan against the open-loop replay, the deviation over time;
//   study: per direct arm the deviation's median and 5-95 % band over time
//     at each level, and violation rates against level; the inverse arms'
//     torque error against level.
// Throws FileError naming a directory with no known result or a speed
// sweep (tabulated, not drawn), or the file whose content is wrong.
std::vector<Figure> write_figures(const std::vector<std::filesystem::path>& dirs,
                                  const std::filesystem::path& out);

// True when `gnuplot` runs.
bool gnuplot_available();
// Runs gnuplot on the figure's script in its directory; false (with
// gnuplot's messages in ID.log) when it fails.
bool draw(const Figure& figure);

}  // namespace gaitlab
