#pragma once
// Everything the agent knows of the world, built from its own observations
// only: the occupancy map, the scene graph, rooms, the latest views of each
// high-level step (for verification and Image goals) and the trajectory.
// One per episode: the maps persist across subtasks (lifelong navigation).
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "stegnav/agent/agent_config.hpp"
#include "stegnav/core/observation.hpp"
#include "stegnav/core/room_priors.hpp"
#include "stegnav/mapping/frontiers.hpp"
#include "stegnav/mapping/grid_planner.hpp"
#include "stegnav/mapping/occupancy_map.hpp"
#include "stegnav/mapping/rooms.hpp"
#include "stegnav/mapping/scene_graph.hpp"

namespace stegnav::agent {

// The views of one high-level step's look-around.
struct StepViews {
  int step = 0;             // episode-wide high-level step counter
  BodyPose pose;
  std::vector<View> views;  // as observed (with detections)
};

class WorldModel {
 public:
  WorldModel(const StegnavConfig& config, RoomPriors priors);

  // A look-around: every view into the occupancy map and the scene graph;
  // the views are kept (the last `keep_steps` look-arounds).
  void integrate_look_around(const Observation& observation, int step);
  // A single view after an action (occupancy only: cheap, keeps the map
  // current while walking), and the body's footprint.
  void integrate_motion(const Observation& observation);
  // A forward step that bumped: the cells just ahead are marked blocked.
  void mark_blocked_ahead(const BodyPose& pose, double distance_m);
  // Forgets the bumps within radius_m of p (a recovery when they wall the
  // body in, as a robot clears its costmap); returns how many were forgotten.
  size_t forget_blocked_near(const Vec3f& p_m, double radius_m);

  // Re-plans from the body's position on the current map; recomputes rooms
  // and frontiers. Call after integrating.
  void refresh(const BodyPose& pose);

  const mapping::OccupancyGrid2D& grid() const { return grid_; }
  const mapping::GridPlanner& planner() const { return *planner_; }
  const std::vector<mapping::Frontier>& frontiers() const { return frontiers_; }
  const mapping::SceneGraph& scene_graph() const { return scene_graph_; }
  const mapping::RoomMap& rooms() const { return rooms_; }
  const std::deque<StepViews>& recent_steps() const { return recent_steps_; }
  float floor_y_m() const { return floor_y_m_; }

  // The bird's-eye picture of this map (mapping/map_picture.hpp).
  RgbImage picture(const std::vector<Vec3f>& trajectory_m, const std::optional<Vec3f>& target_m,
                   const BodyPose& pose) const;

  // The room label at a point ("unknown" when the map has none there).
  std::string room_label_at(const Vec3f& p_m) const;

 private:
  const StegnavConfig& config_;
  RoomPriors priors_;
  mapping::OccupancyMap occupancy_;
  mapping::SceneGraph scene_graph_;
  mapping::OccupancyGrid2D grid_;
  std::unique_ptr<mapping::GridPlanner> planner_;
  std::vector<mapping::Frontier> frontiers_;
  mapping::RoomMap rooms_;
  std::deque<StepViews> recent_steps_;
  std::vector<Vec2f> blocked_points_;  // bumps: forced occupied in every grid
  float floor_y_m_ = 0.0f;
  bool floor_known_ = false;
};

}  // namespace stegnav::agent
