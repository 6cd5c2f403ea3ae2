#include "stegnav/results/merge.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/core/log.hpp"
#include "stegnav/dataset/metrics.hpp"
#include "stegnav/results/manifest.hpp"
#include "stegnav/results/result_reader.hpp"
#include "stegnav/results/result_store.hpp"
#include "stegnav/results/run_summary.hpp"

namespace stegnav::results {
namespace {

// A shard's clock: its wall time and the subtasks that time covers (all of
// its subtasks, unless its last process was a resume). Nothing without a
// summary (a shard still running or killed).
struct ShardClock {
  double wall_seconds = 0.0;
  size_t timed_subtasks = 0;
};

ShardClock shard_clock(const std::string& run_dir, size_t subtasks) {
  const std::string path = run_dir + "/" + kSummaryFile;
  if (!std::filesystem::is_regular_file(path)) return {};
  const nlohmann::json summary = read_json_file(path);
  ShardClock clock;
  clock.wall_seconds = summary.value("wall_seconds", 0.0);
  clock.timed_subtasks = subtasks;
  const auto timing = summary.find("timing");
  if (timing != summary.end() && timing->is_object()) {
    clock.timed_subtasks = timing->value("timed_subtasks", subtasks);
  }
  return clock;
}

}  // namespace

MergeReport merge_runs(const std::vector<std::string>& run_dirs, const std::string& out_dir) {
  if (run_dirs.empty()) throw Error("merge: no run folders given");
  MergeReport report;
  report.shards = run_dirs.size();

  // manifests: one run, different shards
  std::vector<Manifest> manifests;
  std::map<int, std::string> folder_of_shard;
  for (const std::string& dir : run_dirs) {
    manifests.push_back(read_manifest(dir));
    const Manifest& m = manifests.back();
    if (manifests.size() > 1) {
      check_compatible(manifests.front(), m, Compatibility::merge, run_dirs.front() + "/" + kManifestFile,
                       dir + "/" + kManifestFile);
    }
    const auto [it, fresh] = folder_of_shard.emplace(m.shard.index, dir);
    if (!fresh) {
      throw Error(cat("merge: ", dir, " and ", it->second, " are the same shard ", to_string(m.shard)));
    }
  }
  report.shard_count = static_cast<size_t>(manifests.front().shard.count);
  for (int i = 0; i < manifests.front().shard.count; ++i) {
    if (folder_of_shard.count(i) == 0) report.missing_shards.push_back(i);
  }
  if (!report.missing_shards.empty()) {
    log_warn("merge: ", report.missing_shards.size(), " of ", report.shard_count,
             " shards not given; the merged run covers part of the split");
  }

  // results: every subtask and episode once
  std::vector<SubtaskResult> subtasks;
  std::vector<EpisodeResult> episodes;
  std::map<SubtaskKey, std::string> folder_of_subtask;
  std::map<EpisodeKey, std::string> folder_of_episode;
  // the shards ran side by side: the merged run took the longest one's time
  // and its rate is every timed subtask over that
  double wall_seconds = 0.0;
  size_t timed_subtasks = 0;
  for (const std::string& dir : run_dirs) {
    const RunResults results = read_run_results(dir);
    report.dropped_lines += results.torn_subtask_line + results.torn_episode_line + results.dropped_subtask_lines +
                            results.dropped_episode_lines;
    for (const SubtaskResult& s : results.subtasks) {
      const SubtaskKey key{s.record.scene_id, s.record.episode_id.str(), s.record.subtask_index};
      const auto [it, fresh] = folder_of_subtask.emplace(key, dir);
      if (!fresh) {
        throw Error(cat("merge: subtask ", key.index, " of episode ", key.episode, " of scene ", key.scene,
                        " is in both ", it->second, " and ", dir));
      }
      subtasks.push_back(s);
    }
    for (const EpisodeResult& e : results.episodes) {
      const auto [it, fresh] = folder_of_episode.emplace(e.key, dir);
      if (!fresh) {
        throw Error(cat("merge: episode ", e.key.episode, " of scene ", e.key.scene, " is in both ", it->second,
                        " and ", dir));
      }
      episodes.push_back(e);
    }
    const ShardClock clock = shard_clock(dir, results.subtasks.size());
    wall_seconds = std::max(wall_seconds, clock.wall_seconds);
    timed_subtasks += clock.timed_subtasks;
  }
  if (report.dropped_lines > 0) {
    log_warn("merge: ", report.dropped_lines, " torn or partial line(s) in the shards were left out");
  }
  std::sort(subtasks.begin(), subtasks.end(), [](const SubtaskResult& a, const SubtaskResult& b) {
    return SubtaskKey{a.record.scene_id, a.record.episode_id.str(), a.record.subtask_index} <
           SubtaskKey{b.record.scene_id, b.record.episode_id.str(), b.record.subtask_index};
  });
  std::sort(episodes.begin(), episodes.end(),
            [](const EpisodeResult& a, const EpisodeResult& b) { return a.key < b.key; });

  // the merged folder, written like a run of its own
  Manifest merged = manifests.front();
  merged.shard = ShardSpec{};
  merged.resumes.clear();
  merged.merged_from.clear();
  for (size_t i = 0; i < run_dirs.size(); ++i) {
    merged.merged_from.push_back({run_dirs[i], manifests[i].shard, manifests[i].host, manifests[i].start_time});
  }
  ResultStoreOptions options;
  options.sync_each_line = false;  // the shards still hold everything; one sync would do
  {
    ResultStore store(out_dir, OpenMode::create, options);
    for (const SubtaskResult& s : subtasks) store.append_subtask(s);
    for (const EpisodeResult& e : episodes) store.append_episode(e);
  }
  write_manifest(out_dir, merged);
  RunSummary summary =
      summarise_run(subtasks, episodes, dataset::success_protocol(merged.protocol), merged.profile, wall_seconds);
  summary.timed_subtasks = std::min(timed_subtasks, summary.timed_subtasks);
  write_run_summary(out_dir, summary);
  report.episodes = episodes.size();
  report.subtasks = subtasks.size();
  return report;
}

}  // namespace stegnav::results
