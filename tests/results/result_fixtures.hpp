#pragma once
// Hand-made results for the eval tests: subtasks whose stored success agrees
// with their record under the paper protocol (stop within 1.0 m), run
// folders holding them, and a small paper table.
#include <string>
#include <utility>
#include <vector>

#include "stegnav/dataset/metrics.hpp"
#include "stegnav/results/episode_result.hpp"
#include "stegnav/results/manifest.hpp"
#include "stegnav/results/result_store.hpp"
#include "stegnav/results/run_summary.hpp"
#include "stegnav/results/subtask_result.hpp"
#include "stegnav/results/table_format.hpp"

namespace stegnav::test {

inline results::SubtaskResult make_subtask(const std::string& scene, const std::string& episode, int index,
                                        dataset::Modality modality, bool success, double d0_m, double path_m,
                                        results::ErrorCategory cause = results::ErrorCategory::inefficient_exploration) {
  results::SubtaskResult r;
  r.record.scene_id = scene;
  r.record.episode_id = dataset::EpisodeId(episode);
  r.record.subtask_index = index;
  r.record.modality = modality;
  r.record.d0_m = d0_m;
  r.record.path_length_m = path_m;
  r.record.stop_distance_m = success ? 0.5 : 3.0;
  r.record.steps = 40 + index;
  r.record.called_stop = true;
  r.category = "chair";
  r.success = success;
  r.spl = dataset::spl(success, d0_m, path_m);
  r.high_level_steps = 3;
  r.vlm_calls = 4;
  r.prompt_tokens = 1000;
  r.completion_tokens = 50;
  r.vlm_retries = 1;
  r.vlm_fallbacks = 0;
  r.wall_seconds = 1.5;
  r.error_category = success ? results::ErrorCategory::none : cause;
  r.failure_reason = success ? "" : "target never observed";
  return r;
}

inline results::EpisodeResult episode_of(const std::vector<results::SubtaskResult>& subtasks) {
  results::EpisodeResult e;
  e.key = {subtasks.front().record.scene_id, subtasks.front().record.episode_id.str()};
  double spl_sum = 0.0;
  for (const results::SubtaskResult& s : subtasks) {
    ++e.subtasks;
    e.successes += s.success;
    spl_sum += s.spl;
  }
  e.mean_spl = spl_sum / e.subtasks;
  e.wall_seconds = 2.0;
  return e;
}

// Scene "s<k>", episode "e<j>", three subtasks each (object, description,
// image), successes by a fixed pattern: a small run of `episodes` episodes.
inline std::vector<std::vector<results::SubtaskResult>> make_episodes(int scenes, int episodes_per_scene) {
  std::vector<std::vector<results::SubtaskResult>> episodes;
  int n = 0;
  for (int s = 0; s < scenes; ++s) {
    for (int e = 0; e < episodes_per_scene; ++e) {
      std::vector<results::SubtaskResult> subtasks;
      for (int i = 0; i < 3; ++i, ++n) {
        const bool success = n % 3 != 1;
        subtasks.push_back(make_subtask("s" + std::to_string(s), "e" + std::to_string(e), i, dataset::kModalities[i],
                                        success, 2.0 + i, 2.0 + i + (n % 4),
                                        results::kErrorCategories[n % 5]));
      }
      episodes.push_back(subtasks);
    }
  }
  return episodes;
}

inline results::Manifest make_manifest(const std::string& protocol = "paper", results::ShardSpec shard = {}) {
  results::Manifest m = results::manifest_for_this_process({"stegnav", "eval", "--out", "x"});
  m.config = {{"agent", {{"max_steps", 500}}}, {"camera", {{"hfov_deg", 79.0}}}};
  m.seeds = {{"detector", 7}};
  m.vlm_backend = "offline";
  m.protocol = protocol;
  m.profile = "paper";
  m.agent = "stegnav";
  m.ablation = "full";
  m.episodes_dir = "episodes/goat_small";
  m.scenes_dir = "scenes/val";
  m.shard = shard;
  m.prompt_hashes = {{"navigate", "abc123"}};
  return m;
}

// A run folder holding the given episodes, with its manifest and summary.
inline void write_run(const std::string& dir, const results::Manifest& manifest,
                      const std::vector<std::vector<results::SubtaskResult>>& episodes, double wall_seconds) {
  results::ResultStoreOptions fast;
  fast.sync_each_line = false;
  results::ResultStore store(dir, results::OpenMode::create, fast);
  results::write_manifest(dir, manifest);
  for (const auto& subtasks : episodes) {
    for (const results::SubtaskResult& s : subtasks) store.append_subtask(s);
    store.append_episode(episode_of(subtasks));
  }
  results::write_run_summary(dir, results::summarise_run(store.subtasks(), store.episodes(),
                                                   dataset::success_protocol(manifest.protocol), manifest.profile,
                                                   wall_seconds));
}

// A table named "t" of three columns: `first` (without a header group),
// then SR and SPL under the header group `group`.
inline results::Table three_column_table(std::string title, std::string caption, std::string group, std::string first,
                                      std::vector<std::vector<results::Cell>> rows, std::vector<size_t> rules_before) {
  results::Table t;
  t.name = "t";
  t.title = std::move(title);
  t.caption = std::move(caption);
  t.groups = {{"", 1}, {std::move(group), 2}};
  t.columns = {std::move(first), "SR", "SPL"};
  t.rows = std::move(rows);
  t.rules_before = std::move(rules_before);
  return t;
}

}  // namespace stegnav::test
