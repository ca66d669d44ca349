// `gaitlab merge`: the shards of one study, each a study directory
// (results/study_directory.hpp), merged into one.
#pragma once

#include <filesystem>
#include <vector>

#include "io/result_record.hpp"

namespace gaitlab {

// The shards of one study (the same study and the same plan by content)
// merged into `out`, in the study's order, streaming: each part's files are
// read row by row in a k-way merge (two open files per part, one trial of
// each held), so 1,000 shards merge in the memory of one. Checked: every
// part's study.json, its shard (0 .. N-1 each once; a missing one is a
// FileError too, unless allow_incomplete) and a first trial before anything
// is written; then every trial as it is merged, one of the study's and of
// the part's shard and after the part's row before it (FileError naming
// the file, row and column). `out` is the result directory's temporary: a
// failed merge leaves nothing at the final path.
struct MergeSummary {
  std::size_t trials = 0;
  std::size_t expected = 0;         // arms x levels x trials
  std::vector<int> missing_shards;  // only with allow_incomplete
};
MergeSummary merge_study_parts(const std::vector<std::filesystem::path>& parts,
                               const std::filesystem::path& out, ResultRecord record,
                               bool allow_incomplete = false);

}  // namespace gaitlab
