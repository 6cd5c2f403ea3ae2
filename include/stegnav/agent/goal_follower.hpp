#pragma once
// Execution on the agent's own map: walks toward a goal cell along the
// planner's path with discrete actions (turn until the next waypoint is
// within the heading tolerance, then step forward), integrating what it
// sees and re-planning as the map grows, for at most a motion horizon.
#include <vector>

#include "stegnav/agent/embodiment.hpp"
#include "stegnav/agent/world_model.hpp"

namespace stegnav::agent {

struct WalkResult {
  enum class Status { arrived, horizon, blocked, unreachable, out_of_actions };
  Status status = Status::unreachable;
  double travelled_m = 0.0;
  int actions = 0;
  std::vector<Vec3f> path;  // feet positions after each forward step
  BodyPose pose;            // where the walk ended
};
const char* to_string(WalkResult::Status status);

struct WalkRequest {
  Vec2f goal_xz = Vec2f::Zero();  // a world point; projected onto the agent's island
  double arrive_distance_m = 0.3;  // arrived when this close to the projected goal
  double horizon_m = 1.0;          // stop after walking this far
  double projection_max_m = 3.0;   // goals farther than this from the island are unreachable
};

class GoalFollower {
 public:
  GoalFollower(const StegnavConfig& config, WorldModel* world) : config_(config), world_(world) {}

  // `pose` is where the body stands now (updated as it walks).
  WalkResult walk(const WalkRequest& request, Embodiment& body, BodyPose pose);
  // Turns in place until the point is within the heading tolerance.
  BodyPose face(const Vec2f& point_xz, Embodiment& body, BodyPose pose, int* actions);

 private:
  const StegnavConfig& config_;
  WorldModel* world_;
};

// Yaw (degrees, Habitat convention) of the heading from `from` to `to`.
double yaw_toward_deg(const Vec2f& from_xz, const Vec2f& to_xz);

}  // namespace stegnav::agent
