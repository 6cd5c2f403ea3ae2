#pragma once
// The agent's body: a point on the navmesh surface moved by discrete
// actions, as Habitat moves its agent: move_forward asks NavMeshQuery::try_step
// for the step (habitat-sim's tryStep / tryStepNoSliding), the feet follow the
// surface up and down stairs and ramps, and the step counts as a collision
// when it moved less than asked (Habitat's rule). allow_sliding false, as in
// GOAT-Bench's task configs, stops the agent at the first wall its step
// meets; true lets it slide along the wall (habitat-sim's default).
// Per-episode state; the navmesh is shared read-only, the query is the
// caller's (one per thread).
#include <cstdint>

#include "stegnav/core/action.hpp"
#include "stegnav/core/camera.hpp"
#include "stegnav/sim/navmesh.hpp"

namespace stegnav::sim {

struct AgentBodyConfig {
  double forward_step_m = 0.25;   // move_forward distance (in metres), in (0, 10]
  double turn_deg = 30.0;         // turn_left / turn_right amount (in degrees), in (0, 180]
  double tilt_deg = 30.0;         // look_up / look_down amount (in degrees), in (0, 90]
  double sensor_height_m = 1.5;   // camera above the feet (in metres), in [0, 10]
  double min_pitch_deg = -90.0;   // look_down stops here (in degrees), in [-90, 0]
  double max_pitch_deg = 90.0;    // look_up stops here (in degrees), in [0, 90]
  // a blocked step slides along the wall (habitat-sim's default) or stops at
  // it (GOAT-Bench: allow_sliding false, config/tasks/goat_stretch_hm3d.yaml)
  bool allow_sliding = false;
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
  bool collided = false;  // a forward step moved less than asked (it may have moved some)
};

class AgentBody {
 public:
  // The start must snap to the navmesh within 0.5 m (horizontally and
  // vertically); the body stands at the snapped point. Throws stegnav::Error
  // naming the position otherwise. `navmesh` must outlive the body and its
  // copies, which share it.
  AgentBody(NavMeshQuery* navmesh, AgentBodyConfig config, AgentState start);

  StepOutcome apply(Action action);

  const AgentState& state() const { return state_; }
  NavMeshQuery& navmesh() const { return *navmesh_; }
  // Camera at sensor_height_m above the feet, with the body's yaw and pitch.
  CameraPose camera_pose() const;
  const AgentBodyConfig& config() const { return config_; }

  double path_length_m() const { return path_length_m_; }  // distance walked so far (in metres)
  std::int64_t step_count() const { return step_count_; }     // actions applied, of every kind
  std::int64_t collision_count() const { return collision_count_; }

 private:
  StepOutcome move_forward();

  NavMeshQuery* navmesh_;
  AgentBodyConfig config_;
  AgentState state_;
  double path_length_m_ = 0.0;
  std::int64_t step_count_ = 0;
  std::int64_t collision_count_ = 0;
};

}  // namespace stegnav::sim
