// Result files are written whole or not at all: the content goes to a
// temporary file beside the target, which is renamed over it only after
// every byte was written and flushed.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

namespace gaitlab {

// Calls write(stream) on a temporary file in path's directory, then renames
// it to path. A path that exists and is not a regular file (a device, a
// pipe) is refused with FileError before anything is written. If write
// throws or any output fails, the temporary is removed, path is left as it
// was, and FileError (a std::runtime_error) names path. Creates missing
// parent directories.
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write);

}  // namespace gaitlab
