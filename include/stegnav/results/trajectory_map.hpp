#pragma once
// Bird's-eye trajectory maps of chosen subtasks, like the paper's case-study
// figures, drawn from a run folder's traces/ over the scene's ground truth
// (the navigable grid and the target instances' boxes): evaluation-side
// pictures, never shown to an agent.
//
// A map shows the navigable floor (light grey on white), the path walked
// (blue), its start (green disc: the first point, or the previous subtask's
// last point), the chosen frontier goals (orange dots) and object goals
// (purple squares, filled when the chosen node is a target instance; image
// goals as purple diamonds), each numbered in decision order, the target
// instances (red crosses over their footprints, drawn under the goals), the
// stop position (black ring) and a title (episode, subtask, modality,
// category, outcome).
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/core/geometry.hpp"
#include "stegnav/core/image.hpp"
#include "stegnav/dataset/floor_map.hpp"
#include "stegnav/results/subtask_result.hpp"

namespace stegnav::results {

constexpr double kTrajectoryMapPxPerMetre = 40.0;  // map scale (in pixels per metre)
constexpr double kTrajectoryMapMargin_m = 0.5;     // around the floor's bounding box (in metres)
constexpr size_t kDefaultTrajectoryMaps = 6;       // maps a run, at most (stegnav tables --trajectories)

// Which subtasks get a map: the first successful one and the first failed
// one of each error category (unclassified failures count as one), in line
// order, at most `max_maps`. Returns indices into `subtasks`, ascending.
std::vector<size_t> choose_map_subtasks(const std::vector<SubtaskResult>& subtasks, size_t max_maps);

// The ground truth a scene's maps need (dataset::load_floor_map); loaded once a scene.
using MapScene = dataset::FloorMap;

// Draws subtask `result.record.subtask_index` of an episode's trace (the
// "subtasks" array of traces/<scene>__<episode>.json; earlier entries give
// its start). Throws stegnav::Error when the trace has no such subtask.
RgbImage draw_trajectory_map(const MapScene& scene, const nlohmann::json& trace_subtasks,
                             const SubtaskResult& result);

struct TrajectoryMapsOutput {
  std::vector<std::string> files;     // the PNGs written
  std::vector<std::string> warnings;  // one line a run whose maps were skipped (in part or whole)
};

// For each run folder, the maps of choose_map_subtasks(its subtasks.jsonl,
// max_maps_per_run) as out_dir/trajectories/<run folder name>/<scene>__<episode>_<index>.png.
// A run without traces/, or whose scenes are not found under its manifest's
// scenes_dir, only adds a warning. Scenes are loaded once for all runs.
TrajectoryMapsOutput write_trajectory_maps(const std::vector<std::string>& run_dirs, const std::string& out_dir,
                                           size_t max_maps_per_run);

}  // namespace stegnav::results
