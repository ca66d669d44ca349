// Checks an output path before a command does any work: a result never
// replaces a device, a pipe or other special file, and never an input of
// the run that writes it (issue 35, D1 and D2). Both are FileErrors (exit 1)
// naming the output, the input and what to do instead.
#pragma once

#include <filesystem>
#include <span>
#include <string>

namespace gaitlab {

// An input a run reads, by its role in the command ("plan", "torques").
struct InputPath {
  std::string role;
  std::filesystem::path path;
};

// A result file at `out` (renamed over whatever is there): throws unless
// `out` is new or a regular file (through symlinks), and unless it is none
// of `inputs` (the same file by any name, hard links included).
void require_replaceable_file(const std::filesystem::path& out,
                              std::span<const InputPath> inputs = {});

// A result directory at `out` (swapped in whole): throws when `out` is one
// of `inputs` or holds one, a file or a directory at any depth below it.
void require_apart_from_inputs(const std::filesystem::path& out, std::span<const InputPath> inputs);

}  // namespace gaitlab
