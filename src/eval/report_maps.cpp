#include "stegnav/eval/report_maps.hpp"

#include "stegnav/core/error.hpp"
#include "stegnav/core/image_io.hpp"
#include "stegnav/dataset/split_layout.hpp"
#include "stegnav/eval/eval_config.hpp"

namespace stegnav::eval {
namespace {

// the grid the run walked on: its manifest's nav settings, else GOAT's body
// (as stegnav tables draws its maps)
sim::NavGridConfig run_nav_config(const ReportRun& run) {
  try {
    return read_eval_config(run.table.manifest.config, run.folder + "/manifest.json: config").nav;
  } catch (const Error&) {
    sim::NavGridConfig nav;
    nav.agent_radius_m = 0.17;
    return nav;
  }
}

}  // namespace

SubtaskPictures ReportMapDrawer::draw(const ReportRun& run, size_t position, ReportImages* images) {
  SubtaskPictures pictures;
  const ReportSubtask& s = run.subtasks.at(position);
  const nlohmann::json* entry = run.trace_entry(s);
  const auto found = run.traces.find(s.trace_stem);
  if (entry == nullptr || found == run.traces.end()) {
    pictures.trajectory_note = run.has_traces ? "the subtask has no trace" : "the run has no traces/";
    return pictures;
  }
  const sim::NavGridConfig nav = run_nav_config(run);
  std::string mesh;
  try {
    mesh = dataset::resolve_scene_mesh(run.table.manifest.scenes_dir, s.result.record.scene_id);
  } catch (const Error& e) {
    pictures.trajectory_note = cat("the scene is not found: ", e.what());
    return pictures;
  }
  const std::string key = cat(mesh, "|", nav.cell_size_m, "|", nav.agent_radius_m, "|", nav.agent_height_m, "|",
                              nav.max_climb_m, "|", nav.max_slope_deg);
  if (failures_.count(key)) {
    pictures.trajectory_note = failures_.at(key);
    return pictures;
  }
  auto scene = scenes_.find(key);
  if (scene == scenes_.end()) {
    try {
      scene = scenes_.emplace(key, load_map_scene(mesh, nav)).first;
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

}  // namespace stegnav::eval
