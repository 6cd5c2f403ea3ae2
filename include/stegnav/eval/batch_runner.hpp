#pragma once
// `stegnav eval`: every episode of a split, episodes in parallel threads
// (one simulator and one agent each, scene assets shared read-only), into a
// crash-safe run folder (result_store.hpp) with a manifest and a summary.
#include <string>
#include <vector>

#include "stegnav/eval/eval_config.hpp"
#include "stegnav/results/manifest.hpp"
#include "stegnav/results/run_summary.hpp"

namespace stegnav::eval {

struct EvalOptions {
  EvalConfig config;
  std::string config_source = "(built-in paper defaults)";
  std::string scenes_dir;
  std::string episodes_dir;
  std::string out_dir;
  results::ShardSpec shard;                       // i/N: every N-th episode from the i-th
  bool resume = false;
  bool first_episode_per_scene = false;  // the paper's ablation protocol
  int max_episodes = 0;                  // 0 = all (after the shard and first-episode filters)
  bool write_traces = true;              // traces/<scene>__<episode>.json
  bool trace_images = false;             // every prompt image, once, as traces/images/<sha256>.png
  std::vector<std::string> command_line;
};

// Runs the evaluation; returns the summary written to summary.json. Bad
// input of the whole run (missing folders, a config error, an incompatible
// manifest on resume) throws stegnav::Error; an episode that throws is
// recorded as crashed and the run goes on.
results::RunSummary run_evaluation(const EvalOptions& options);

}  // namespace stegnav::eval
