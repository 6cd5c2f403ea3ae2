// stegnav merge: shard run folders into one run folder.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/results/manifest.hpp"
#include "stegnav/results/merge.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kMergeHelp = R"(usage: stegnav merge RUN_DIR... --out DIR

Combines the run folders of `stegnav eval --shard i/N` runs of one config
into the run folder DIR: subtasks.jsonl and episodes.jsonl (sorted by scene,
episode, subtask), summary.json recomputed from them, and manifest.json
listing the shards under merged_from. The shards' manifests must agree
(config, seeds, protocol, profile, agent, ablation, VLM, split, shard count)
and each subtask must be in one shard only; otherwise nothing is written.
Torn or partial lines of unfinished shards are left out, with a warning.
See docs/evaluation.md.

options:
  --out DIR   the merged run folder (must not hold results yet)
)";

}  // namespace

int run_merge(const Arguments& arguments) {
  Args args("stegnav merge", arguments);
  if (args.flag("--help")) {
    std::printf("%s", kMergeHelp);
    return 0;
  }
  const std::string out = args.required("--out");
  const std::vector<std::string> runs = args.positionals();
  args.finish();
  if (runs.empty()) throw Error("stegnav merge: expected shard run folders (see stegnav merge --help)");
  const results::MergeReport report = results::merge_runs(runs, out);
  std::string missing;
  for (int shard : report.missing_shards) missing += (missing.empty() ? "" : ", ") + results::to_string(results::ShardSpec{shard, static_cast<int>(report.shard_count)});
  std::printf("merged %zu shard(s) of %zu into %s: %zu episodes, %zu subtasks%s%s\n", report.shards,
              report.shard_count, out.c_str(), report.episodes, report.subtasks,
              missing.empty() ? "" : "; missing shards: ", missing.c_str());
  return 0;
}

}  // namespace stegnav::cli
