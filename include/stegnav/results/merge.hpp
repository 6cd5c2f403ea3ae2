#pragma once
// Merging the run folders of `--shard i/N` runs into one run folder: the
// shards' manifests must agree (check_compatible, Compatibility::merge) and
// come from different shards; a subtask in two shards is an error. The
// merged folder gets subtasks.jsonl and episodes.jsonl sorted by (scene,
// episode, index), summary.json recomputed from those lines (wall_seconds
// = the longest shard's, as they ran side by side) and a manifest listing
// the shards under merged_from.
#include <string>
#include <vector>

namespace stegnav::results {

struct MergeReport {
  size_t shards = 0;          // run folders merged
  size_t shard_count = 1;     // N of their --shard i/N
  std::vector<int> missing_shards;  // indices in [0, N) not given (merged anyway, with a warning)
  size_t episodes = 0;        // done episodes in the merged run
  size_t subtasks = 0;        // subtask lines in the merged run
  size_t dropped_lines = 0;   // torn or partial lines the shards held (not merged)
};

// Throws stegnav::Error naming the folders for incompatible manifests, a shard
// given twice, a subtask in two shards, or an `out_dir` that already holds results.
MergeReport merge_runs(const std::vector<std::string>& run_dirs, const std::string& out_dir);

}  // namespace stegnav::results
