// What the lab accepts as an input file (issue 35, D6): a regular file,
// through symlinks, of at most a byte limit. A device, a pipe or a socket is
// refused at once, by kind, instead of read for ever (/dev/zero,
// /dev/urandom) or waited on (a FIFO). Errors are FileErrors naming the path.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace gaitlab {

// The most bytes a table input (a trajectory, kinematics or torque file, an
// OpenSim motion) may have: 10^7 rows of the schema's 21 columns at full
// precision, the largest `gaitlab sample` writes, with room.
inline constexpr std::uintmax_t kMaxTableBytes = std::uintmax_t{8} << 30;
// The same for a document (JSON, INI, XML): results and configurations are
// megabytes at most.
inline constexpr std::uintmax_t kMaxDocumentBytes = std::uintmax_t{256} << 20;

// "a directory", "a character device", "a block device", "a pipe",
// "a socket", or "not a regular file".
const char* file_kind_name(const std::filesystem::file_status& status);

// Throws FileError "PATH: is a character device, not a regular file ..." or
// "PATH: N bytes, beyond the M an input may have" (a missing path passes:
// the reader's own message names it).
void require_input_file(const std::filesystem::path& path, std::uintmax_t limit);

// A document's text (an INI file), checked as above, without a leading
// UTF-8 byte-order mark (the CSV and .mot readers skip one too: issue 35,
// D11). Throws FileError "PATH: cannot open ..." when it cannot be read.
std::string read_document_text(const std::filesystem::path& path);

}  // namespace gaitlab
