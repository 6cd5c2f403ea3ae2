#include "stegnav/results/report_maps.hpp"

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/image_io.hpp"
#include "stegnav/dataset/split_layout.hpp"

namespace stegnav::results {
SubtaskPictures ReportMapDrawer::draw(const ReportRun& run, size_t position, ReportImages* images) {
  SubtaskPictures pictures;
  const ReportSubtask& s = run.subtasks.at(position);
  const nlohmann::json* entry = run.trace_entry(s);
  const auto found = run.traces.find(s.trace_stem);
  if (entry == nullptr || found == run.traces.end()) {
    pictures.trajectory_note = run.has_traces ? "the subtask has no trace" : "the run has no traces/";
    return pictures;
  }
  const nlohmann::json& config = run.table.manifest.config;
  const nlohmann::json nav = config.is_object() && config.contains("navmesh") ? config.at("navmesh") : nlohmann::json();
  std::string mesh;
  try {
    mesh = dataset::resolve_scene_mesh(run.table.manifest.scenes_dir, s.result.record.scene_id);
  } catch (const Error& e) {
    pictures.trajectory_note = cat("the scene is not found: ", e.what());
    return pictures;
  }
  const std::string key = dataset::floor_map_key(mesh, nav);
  if (failures_.count(key)) {
    pictures.trajectory_note = failures_.at(key);
    return pictures;
  }
  auto scene = scenes_.find(key);
  if (scene == scenes_.end()) {
    try {
      scene = scenes_.emplace(key, dataset::load_floor_map(mesh, nav)).first;
    } catch (const Error& e) {
      failures_[key] = cat("the scene cannot be loaded: ", e.what());
      pictures.trajectory_note = failures_.at(key);
      return pictures;
    }
  }
  try {
    const RgbImage image = draw_trajectory_map(scene->second, found->second, s.result);
    const std::string name = s.page.substr(0, s.page.size() - 5) + "_trajectory.png";
    write_rgb_png(images->path_for(name, &pictures.trajectory_map), image);
  } catch (const Error& e) {
    pictures.trajectory_map.clear();
    pictures.trajectory_note = e.what();
  }
  return pictures;
}

}  // namespace stegnav::results
