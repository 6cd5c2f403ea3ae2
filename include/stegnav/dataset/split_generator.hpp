#pragma once
// `stegnav gen-episodes`: episodes for every scene of a folder, written as a
// split in GOAT-Bench's layout:
//   <out>/content/<name>.json.gz        the scene's episodes and goals
//   <out>/content/<name>/images/*.png   its image goals (GOAT only)
//   <out>/generation.json               what was made and how long it took
// The scenes folder holds HM3D-layout scene folders <NNNNN-name>/ (as
// `stegnav gen-scenes` writes under scenes/<split>/); a scene's scene_id is
// "<scenes folder name>/<NNNNN-name>/<name>.glb", e.g. "val/00001-abc/abc.glb",
// which split_layout.hpp's resolve_scene_mesh finds from the scenes' parent.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/dataset/generation_scene.hpp"
#include "stegnav/dataset/goat_generator.hpp"
#include "stegnav/dataset/objectnav_generator.hpp"

namespace stegnav::dataset {

enum class EpisodeKind { goat, objectnav };
// "goat" or "objectnav"; throws stegnav::Error for another name.
EpisodeKind parse_episode_kind(const std::string& name);
std::string to_string(EpisodeKind kind);

struct SplitGeneratorConfig {
  EpisodeKind kind = EpisodeKind::goat;
  int episodes_per_scene = 10;  // >= 1; sets goat.episodes and objectnav.episodes
  std::uint64_t seed = 0;       // each scene's seed is derived from it and the scene's name
  SceneGoalConfig goals;        // navmesh (GOAT's agent), view points
  GoatGeneratorConfig goat;
  ObjectNavGeneratorConfig objectnav;
};

struct SceneGenerationRecord {
  std::string scene;      // "00001-abc"
  std::string file;       // the episode file written
  size_t episodes = 0, subtasks = 0;
  size_t goals = 0;       // goal instances with view points in the scene
  size_t view_points = 0;
  size_t images = 0;      // image goals rendered
  size_t rejected = 0;    // drawn episodes the oracle did not solve (dropped)
  double load_seconds = 0.0, view_point_seconds = 0.0, image_seconds = 0.0, seconds = 0.0;
};

struct SplitGenerationReport {
  std::vector<SceneGenerationRecord> scenes;
  std::vector<SubtaskRecord> oracle_records;  // the geodesic oracle on every kept episode
  double seconds = 0.0;
};

// Scene folders under `scenes_dir` (holding <name>.glb and
// <name>.scene_info.json), sorted; throws stegnav::Error when there are none.
std::vector<std::string> scene_folders(const std::string& scenes_dir);

using SceneProgress = std::function<void(const SceneGenerationRecord& record, size_t done, size_t total)>;
SplitGenerationReport generate_split(const std::string& scenes_dir, const std::string& out_dir,
                                     const SplitGeneratorConfig& config, const SceneProgress& progress = {});
// Counts, timings, and the oracle's SR and SPL under each protocol.
nlohmann::json to_json(const SplitGenerationReport& report, const SplitGeneratorConfig& config);

}  // namespace stegnav::dataset
