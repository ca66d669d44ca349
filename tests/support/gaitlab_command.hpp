// The gaitlab executable run as a user runs it: its exit status and what it
// printed, for the CLI tests.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "support/temp_dir.hpp"

namespace gaitlab::test {

struct CommandResult {
  int status;  // the exit status; -1 when killed by a signal
  std::string out;
  std::string err;
};

// A shell command line, its output captured in dir.
inline CommandResult shell(const TempDir& dir, const std::string& command) {
  const std::string line =
      command + " >" + (dir / "stdout").string() + " 2>" + (dir / "stderr").string();
  const int raw = std::system(line.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read_text(dir / "stdout"),
          read_text(dir / "stderr")};
}

// `gaitlab ARGS` (ARGS as on a shell command line).
inline CommandResult gaitlab(const TempDir& dir, const std::string& args) {
  return shell(dir, std::string(GAITLAB_EXECUTABLE) + " " + args);
}

// The same with a wall-clock limit: a hang shows as status 124 (timeout's),
// not as a test that never ends.
inline CommandResult gaitlab_within(const TempDir& dir, int seconds, const std::string& args) {
  return shell(dir, "timeout " + std::to_string(seconds) + " " + GAITLAB_EXECUTABLE + " " + args);
}

inline int lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

}  // namespace gaitlab::test
