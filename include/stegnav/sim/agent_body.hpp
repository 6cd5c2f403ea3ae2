#pragma once
// The agent's body: a cylinder on the NavGrid moved by discrete actions, as
// GOAT-Bench's Habitat config (allow_sliding: false): a forward step whose
// straight segment is not walkable leaves the agent where it was and counts
// as a collision. Per-episode state; the grid is shared read-only.
#include <cstdint>

#include "stegnav/core/action.hpp"
#include "stegnav/core/camera.hpp"
#include "stegnav/sim/nav_grid.hpp"

namespace stegnav::sim {

struct AgentBodyConfig {
  double forward_step_m = 0.25;   // move_forward distance (in metres), in (0, 10]
  double turn_deg = 30.0;         // turn_left / turn_right amount (in degrees), in (0, 180]
  double tilt_deg = 30.0;         // look_up / look_down amount (in degrees), in (0, 90]
  double sensor_height_m = 1.5;   // camera above the feet (in metres), in [0, 10]
  double min_pitch_deg = -90.0;   // look_down stops here (in degrees), in [-90, 0]
  double max_pitch_deg = 90.0;    // look_up stops here (in degrees), in [0, 90]
  // Throws stegnav::Error naming the bad field, e.g. "body.turn_deg = 0: must be in (0, 180]".
  void validate() const;
};

struct AgentState {
  Vec3f position_m = Vec3f::Zero();  // feet, on the floor (in world metres)
  double yaw_deg = 0.0;              // heading; 0 looks along -z, positive turns left
  double pitch_deg = 0.0;            // camera tilt; > 0 looks up
};

struct StepOutcome {
  bool moved = false;     // the position changed
  bool collided = false;  // a forward step was blocked (the agent did not move)
};

class AgentBody {
 public:
  // The start must be on the grid: its (x, z) column must hold a floor
  // within 0.5 m of its y (snap it with NavGrid::snap first); its y is set
  // to that floor. Throws stegnav::Error naming the position otherwise.
  AgentBody(const NavGrid& grid, AgentBodyConfig config, AgentState start);

  StepOutcome apply(Action action);

  const AgentState& state() const { return state_; }
  NavNodeId node() const { return node_; }
  // Camera at sensor_height_m above the feet, with the body's yaw and pitch.
  CameraPose camera_pose() const;
  const AgentBodyConfig& config() const { return config_; }

  double path_length_m() const { return path_length_m_; }  // distance walked so far (in metres)
  std::int64_t step_count() const { return step_count_; }     // actions applied, of every kind
  std::int64_t collision_count() const { return collision_count_; }

 private:
  StepOutcome move_forward();

  const NavGrid& grid_;
  AgentBodyConfig config_;
  AgentState state_;
  NavNodeId node_ = kNoNavNode;
  double path_length_m_ = 0.0;
  std::int64_t step_count_ = 0;
  std::int64_t collision_count_ = 0;
};

}  // namespace stegnav::sim
