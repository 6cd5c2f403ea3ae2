#pragma once
// One scene made ready for episode generation: its mesh, navmesh and
// scene_info.json loaded, the island the episodes use chosen, and the view
// points of every object on it measured.
//
// The navmesh: the .navmesh beside the mesh when it was baked with the
// settings asked, else baked (sim::navmesh_for_scene), as the evaluation
// finds it, so that episodes and runs measure on the same surface.
//
// The island: the navmesh's islands include tops of tables, beds and, in
// closed test rooms, roofs. The one chosen is the island from which most
// objects have a view point (ties: the larger island), so every goal made
// from this scene is reachable from every start on it.
#include <memory>
#include <string>
#include <vector>

#include "stegnav/dataset/view_points.hpp"
#include "stegnav/scene/scene_info.hpp"
#include "stegnav/sim/navmesh.hpp"
#include "stegnav/sim/ray_caster.hpp"

namespace stegnav::dataset {

struct SceneGoalConfig {
  sim::NavMeshSettings navmesh = sim::goat_navmesh_settings();  // GOAT-Bench's agent and rebake
  sim::NavMeshSource navmesh_source = sim::NavMeshSource::automatic;
  ViewPointConfig views;
};

// An object with at least one view point on the chosen island.
struct SceneGoal {
  const scene::ObjectInfo* object = nullptr;  // in GenerationScene::info()
  GoalObjectId id;                            // "<category>_<semantic id>"
  std::shared_ptr<const ObjectVisibility> visibility;
  std::vector<ViewPoint> view_points;         // best IoU first
  int storey = 0;                             // its room's storey (GenerationScene::storey_of)
};

class GenerationScene {
 public:
  // `scene_dir` is an HM3D-layout folder <NNNNN-name>/ holding <name>.glb,
  // <name>.semantic.{glb,txt} and <name>.scene_info.json; `scene_id` is what
  // the episodes will call it. Throws stegnav::Error naming the file missing
  // or bad, or the scene when no object has a view point.
  GenerationScene(const std::string& scene_dir, std::string scene_id, const SceneGoalConfig& config);
  // goals point into info(): not copied
  GenerationScene(const GenerationScene&) = delete;
  GenerationScene& operator=(const GenerationScene&) = delete;

  const std::string& folder_name() const { return folder_name_; }  // "00001-abc"
  const std::string& name() const { return name_; }                // "abc"
  const std::string& scene_id() const { return scene_id_; }
  const scene::SceneInfo& info() const { return info_; }
  const sim::RayCasterPtr& caster() const { return caster_; }
  const std::shared_ptr<const sim::NavMesh>& navmesh() const { return navmesh_; }
  const SceneGoalConfig& config() const { return config_; }

  int island() const { return island_; }  // the navmesh island of every start and goal
  const std::vector<SceneGoal>& goals() const { return goals_; }  // in id order
  std::vector<const SceneGoal*> goals_of(const std::string& category) const;
  std::vector<std::string> goal_categories() const;  // sorted
  const SceneGoal* goal_of_object(std::uint32_t id) const;
  // Storeys: the scene info's (1 for scenes without stairs); a point's storey
  // is the one whose floor is nearest below it (clamped), a goal's is its room's.
  int storeys() const { return info_.storeys; }
  int storey_at(float y_m) const;
  int storey_of(const SceneGoal& goal) const { return goal.storey; }
  float floor_y(int storey) const { return static_cast<float>(storey * info_.storey_height_m); }

  double load_seconds() const { return load_seconds_; }         // mesh, scene info, navmesh
  double view_point_seconds() const { return view_seconds_; }   // island choice and IoU rendering

 private:
  void choose_island(const std::vector<std::vector<ViewCell>>& cells);
  void measure_goals(std::vector<std::shared_ptr<const ObjectVisibility>> objects,
                     const std::vector<std::vector<ViewCell>>& cells);

  std::string folder_name_, name_, scene_id_;
  SceneGoalConfig config_;
  scene::SceneInfo info_;
  sim::RayCasterPtr caster_;
  std::shared_ptr<const sim::NavMesh> navmesh_;
  int island_ = -1;
  std::vector<SceneGoal> goals_;
  double load_seconds_ = 0.0, view_seconds_ = 0.0;
};

}  // namespace stegnav::dataset
