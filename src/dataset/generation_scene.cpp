#include "stegnav/dataset/generation_scene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/sim/scene_loader.hpp"
#include "stegnav/core/elapsed.hpp"

namespace stegnav::dataset {
namespace {

// "00001-abc" -> "abc" (HM3D's folder and file names).
std::string name_of_folder(const std::string& folder) {
  const size_t dash = folder.find('-');
  return dash == std::string::npos ? folder : folder.substr(dash + 1);
}

}  // namespace

GenerationScene::GenerationScene(const std::string& scene_dir, std::string scene_id, const SceneGoalConfig& config)
    : scene_id_(std::move(scene_id)), config_(config) {
  const auto start = std::chrono::steady_clock::now();
  folder_name_ = std::filesystem::path(scene_dir).filename().string();
  if (folder_name_.empty()) folder_name_ = std::filesystem::path(scene_dir).parent_path().filename().string();
  name_ = name_of_folder(folder_name_);
  const std::string base = (std::filesystem::path(scene_dir) / name_).string();
  info_ = scene::read_scene_info(base + ".scene_info.json");
  const sim::SceneAssetPtr asset = sim::load_scene(base + ".glb");
  caster_ = std::make_shared<const sim::RayCaster>(asset);
  navmesh_ = sim::navmesh_for_scene(asset->mesh, base + ".glb", asset->name, config_.navmesh, config_.navmesh_source)
                 .navmesh;
  load_seconds_ = seconds_since(start);

  const auto views_start = std::chrono::steady_clock::now();
  std::vector<std::shared_ptr<const ObjectVisibility>> objects;
  std::vector<std::vector<ViewCell>> cells;
  for (const scene::ObjectInfo& object : info_.objects) {
    objects.push_back(std::make_shared<const ObjectVisibility>(caster_, object.id));
    cells.push_back(view_cells(*navmesh_, objects.back()->box(), config_.views));
  }
  choose_island(cells);
  measure_goals(std::move(objects), cells);
  view_seconds_ = seconds_since(views_start);
  // each goal's storey once: its room's, else the one under its box
  for (SceneGoal& goal : goals_) {
    goal.storey = storey_at(goal.object->bounds_m.min_m.y());
    for (const scene::RoomInfo& room : info_.rooms) {
      if (room.region_id == goal.object->region_id) goal.storey = room.storey;
    }
  }
  if (goals_.empty()) throw Error(cat(base, ".glb: no object has a view point on the navigable floor"));
}

void GenerationScene::choose_island(const std::vector<std::vector<ViewCell>>& cells) {
  // objects with a view cell on each island
  std::map<int, size_t> objects_on;
  for (const std::vector<ViewCell>& object_cells : cells) {
    std::set<int> islands;
    for (const ViewCell& cell : object_cells) islands.insert(cell.island);
    for (int island : islands) ++objects_on[island];
  }
  if (objects_on.empty()) throw Error(cat(scene_id_, ": no object has a navigable cell within reach"));
  // most objects; islands are numbered largest first, so the first maximum is the larger one
  island_ = std::max_element(objects_on.begin(), objects_on.end(), [](const auto& a, const auto& b) {
              return a.second < b.second || (a.second == b.second && a.first > b.first);
            })->first;
}

void GenerationScene::measure_goals(std::vector<std::shared_ptr<const ObjectVisibility>> objects,
                                    const std::vector<std::vector<ViewCell>>& cells) {
  for (size_t i = 0; i < info_.objects.size(); ++i) {
    SceneGoal goal;
    goal.object = &info_.objects[i];
    goal.id = goal_object_id(goal.object->category, goal.object->id);
    goal.visibility = objects[i];
    for (const ViewCell& cell : cells[i]) {
      if (cell.island != island_) continue;
      bool kept = false;
      const ViewPoint point = measure_view_point(*goal.visibility, cell.position_m, config_.views, &kept);
      if (kept) goal.view_points.push_back(point);
    }
    if (goal.view_points.empty()) continue;
    std::stable_sort(goal.view_points.begin(), goal.view_points.end(),
                     [](const ViewPoint& a, const ViewPoint& b) { return a.iou > b.iou; });
    goals_.push_back(std::move(goal));
  }
}

std::vector<const SceneGoal*> GenerationScene::goals_of(const std::string& category) const {
  std::vector<const SceneGoal*> goals;
  for (const SceneGoal& goal : goals_) {
    if (goal.object->category == category) goals.push_back(&goal);
  }
  return goals;
}

std::vector<std::string> GenerationScene::goal_categories() const {
  std::set<std::string> categories;
  for (const SceneGoal& goal : goals_) categories.insert(goal.object->category);
  return {categories.begin(), categories.end()};
}

int GenerationScene::storey_at(float y_m) const {
  if (info_.storeys < 2 || !(info_.storey_height_m > 0.0)) return 0;
  const int k = static_cast<int>(std::floor((y_m + 0.5) / info_.storey_height_m));
  return std::clamp(k, 0, info_.storeys - 1);
}


const SceneGoal* GenerationScene::goal_of_object(std::uint32_t id) const {
  for (const SceneGoal& goal : goals_) {
    if (goal.object->id == id) return &goal;
  }
  return nullptr;
}

}  // namespace stegnav::dataset
