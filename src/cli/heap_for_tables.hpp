// The process's heap set up for a command that holds a few tables of many
// megabytes (`gaitlab inverse` on 10^4-10^6 rows). Such a command takes a
// page fault per 4 KiB of every table it allocates, and glibc maps each
// large table anew and returns it on free: 11,500 faults for a 48,001-row
// inverse, at ~9 us each on the lab's machine (measured) more than its
// whole budget. Kept on the heap, a freed table's pages are reused, and with
// transparent huge pages (the kernel's "madvise" mode) one fault maps 2 MiB:
// 700-1,000 faults for the same run.
#pragma once

namespace gaitlab::cli {

// Best effort and process-wide, so a command calls it first, before its
// threads start: glibc keeps tables below 32 MiB on one heap and never trims
// it, and the heap's first 96 MiB are advised for huge pages. Where
// glibc or the kernel refuses (another allocator, huge pages off), nothing
// changes but the speed.
void prepare_heap_for_tables();

}  // namespace gaitlab::cli
