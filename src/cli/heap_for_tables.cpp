#include "cli/heap_for_tables.hpp"

#include <malloc.h>
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace gaitlab::cli {
namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;
constexpr std::uintptr_t kHugePage = 2 * kMiB;

}  // namespace

void prepare_heap_for_tables() {
  // One arena (the command's few threads allocate little but tables), tables
  // on the heap (32 MiB is glibc's largest threshold), the heap never
  // trimmed and grown in 64 MiB steps.
  if (mallopt(M_ARENA_MAX, 1) != 1 || mallopt(M_MMAP_THRESHOLD, 32 * kMiB) != 1 ||
      mallopt(M_TRIM_THRESHOLD, 1024 * kMiB) != 1 || mallopt(M_TOP_PAD, 64 * kMiB) != 1) {
    return;
  }
  {
    // Grows the heap to ~96 MiB of address space, of which only the
    // allocator's two boundary pages are touched here.
    std::vector<char> growth;
    growth.reserve(31 * kMiB);
  }
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);) {
    if (!line.ends_with("[heap]")) continue;
    std::uintptr_t start = 0, end = 0;
    if (std::sscanf(line.c_str(), "%lx-%lx", &start, &end) != 2) return;
    start = (start + kHugePage - 1) & ~(kHugePage - 1);
    if (end > start) madvise(reinterpret_cast<void*>(start), end - start, MADV_HUGEPAGE);
    return;
  }
}

}  // namespace gaitlab::cli
