#include "io/output_path.hpp"

#include <system_error>

#include "io/file_error.hpp"
#include "io/input_file_check.hpp"

namespace gaitlab {
namespace {

namespace fs = std::filesystem;

// The path with every symlink of its existing part resolved and "." and
// ".." removed, so that two names of one place compare equal.
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  if (ec) r = fs::absolute(p).lexically_normal();
  if (r.filename().empty()) r = r.parent_path();  // "dir/" -> "dir"
  return r;
}

// True when `inner` is `outer` or lies below it.
bool holds(const fs::path& outer, const fs::path& inner) {
  auto o = outer.begin(), i = inner.begin();
  for (; o != outer.end(); ++o, ++i) {
    if (i == inner.end() || *o != *i) return false;
  }
  return true;
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  const bool same = fs::equivalent(a, b, ec);
  return !ec && same;
}

[[noreturn]] void refuse_input(const fs::path& out, const InputPath& input, const char* how) {
  throw FileError(out.string() + ": " + how + " the " + input.role + " input " +
                  input.path.string() + "; the result would replace it, so choose another --out");
}

}  // namespace

void require_replaceable_file(const fs::path& out, std::span<const InputPath> inputs) {
  if (out.empty()) throw FileError("an output's name is empty: give it a path");
  std::error_code ec;
  const fs::file_status status = fs::status(out, ec);
  if (fs::exists(status) && !fs::is_regular_file(status)) {
    throw FileError(out.string() + ": exists and is " + file_kind_name(status) +
                    "; a result replaces its file whole, so --out must be a regular file or a "
                    "new path");
  }
  const fs::path where = resolved(out);
  for (const InputPath& input : inputs) {
    if (same_file(out, input.path) || resolved(input.path) == where) {
      refuse_input(out, input, "is");
    }
  }
}

void require_apart_from_inputs(const fs::path& out, std::span<const InputPath> inputs) {
  if (out.empty()) throw FileError("an output's name is empty: give it a path");
  const fs::path where = resolved(out);
  for (const InputPath& input : inputs) {
    const fs::path in = resolved(input.path);
    if (in == where || same_file(out, input.path)) refuse_input(out, input, "is");
    if (holds(where, in)) refuse_input(out, input, "holds");
  }
}

}  // namespace gaitlab
