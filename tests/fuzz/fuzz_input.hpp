// What every fuzz harness shares: the readers take paths, so each input is
// written to a file first; and the rule the harnesses check beyond the
// sanitizers: a reader either reads the file or refuses it with one line
// that begins with the file's name (README, "Exit statuses"). A message that
// does not name the file, or spans lines, aborts: the fuzzer reports it.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

namespace gaitlab::fuzz {

// A file of this process for the harness `name`, rewritten for each input.
inline std::filesystem::path input_file(const std::string& name, const std::string& extension) {
  return std::filesystem::temp_directory_path() /
         ("gaitlab_fuzz_" + std::to_string(::getpid()) + "_" + name + extension);
}

inline void write_input(const std::filesystem::path& path, const std::uint8_t* data,
                        std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) std::abort();  // the harness's own failure, not the reader's
}

// read(path); an exception is a refusal, checked to be one line naming the
// file.
template <typename Read>
void read_or_refuse(const std::filesystem::path& path, Read&& read) {
  try {
    read(path);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    if (what.rfind(path.string(), 0) != 0 || what.find('\n') != std::string::npos) {
      std::fprintf(stderr, "fuzz: a refusal that is not one line naming %s:\n%s\n", path.c_str(),
                   what.c_str());
      std::abort();
    }
  }
}

}  // namespace gaitlab::fuzz
