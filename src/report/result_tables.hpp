// The tables of a study of the paper's problem, each built from the
// files the commands wrote (never from numbers typed in): the speed sweep,
// the optimizers, the integrators, and the direct, inverse and paired
// sensitivity studies, and the reproduction study.
#pragma once

#include <filesystem>
#include <vector>

#include "report/table.hpp"

namespace gaitlab {

// From DIR/sweep.csv and DIR/sweep.json (gaitlab sweep).
Table speed_sweep_table(const std::filesystem::path& dir);
// One row per DIR/summary.json (gaitlab optimize, one solver each).
Table optimizer_table(const std::vector<std::filesystem::path>& dirs);
// One row per DIR/replay.json (gaitlab replay, one method and tolerance each).
Table integrator_table(const std::vector<std::filesystem::path>& dirs);
// From DIR/summary.csv and DIR/study.json (gaitlab study): the direct arms,
// the inverse arms, and both side by side when the study has both.
Table direct_sensitivity_table(const std::filesystem::path& dir);
Table inverse_sensitivity_table(const std::filesystem::path& dir);
Table paired_table(const std::filesystem::path& dir);

// From DIR/reproduction.csv and DIR/reproduction.json (gaitlab reproduce).
Table reproduction_table(const std::filesystem::path& dir);
// gaitlab sensitivity: the ten parameters whose 1 % error moves the step most.
Table parameter_sensitivity_table(const std::filesystem::path& dir);
// A gain scan's window per perturbation, level and delay (gaitlab gain-scan).
Table feedback_window_table(const std::filesystem::path& dir);

enum class ResultKind {
  sweep,
  optimize,
  replay,
  study,
  reproduction,
  sensitivity,
  gain_scan,
  unknown
};
// What a result directory holds, by the files in it.
ResultKind result_kind(const std::filesystem::path& dir);
// The file that makes it that kind (DIR/study.json, ...): errors in reading
// the directory's content are named with it.
std::filesystem::path result_file(const std::filesystem::path& dir);

// Every table the directories support, in the order above. Throws
// FileError naming a directory that holds no known result, or the file
// whose content is wrong (a missing key, a wrong type).
std::vector<Table> tables_for(const std::vector<std::filesystem::path>& dirs);

}  // namespace gaitlab
