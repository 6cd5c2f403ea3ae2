#include "stegnav/agent/goal_follower.hpp"

#include <cmath>

namespace stegnav::agent {
namespace {

constexpr int kForwardStepsBetweenReplans = 4;
constexpr int kMaxCollisions = 3;
constexpr double kBumpRecoveryRadiusM = 0.8;  // bumps forgotten around a walled-in body
constexpr float kWaypointReachedM = 0.15f;


}  // namespace

const char* to_string(WalkResult::Status status) {
  switch (status) {
    case WalkResult::Status::arrived: return "arrived";
    case WalkResult::Status::horizon: return "horizon";
    case WalkResult::Status::blocked: return "blocked";
    case WalkResult::Status::unreachable: return "unreachable";
    case WalkResult::Status::out_of_actions: return "out_of_actions";
  }
  return "unreachable";
}

double yaw_toward_deg(const Vec2f& from_xz, const Vec2f& to_xz) {
  // heading(yaw) = (-sin yaw, -cos yaw) on (x, z)
  const Vec2f d = to_xz - from_xz;
  return rad_to_deg(std::atan2(-d.x(), -d.y()));
}

BodyPose GoalFollower::face(const Vec2f& point_xz, Embodiment& body, BodyPose pose, int* actions) {
  for (int turns = 0; turns < 12 && body.actions_left() > 1; ++turns) {
    const double diff = wrap_deg(yaw_toward_deg(xz(pose.position_m), point_xz) - pose.yaw_deg);
    if (std::abs(diff) <= config_.heading_tolerance_deg) break;
    const Observation obs = body.execute(diff > 0 ? Action::turn_left : Action::turn_right);
    ++*actions;
    world_->integrate_motion(obs);
    pose = obs.pose;
  }
  return pose;
}

WalkResult GoalFollower::walk(const WalkRequest& request, Embodiment& body, BodyPose pose) {
  WalkResult result;
  result.pose = pose;
  int collisions = 0;
  int forward_since_plan = kForwardStepsBetweenReplans;  // plan at once
  std::vector<Vec2f> waypoints;
  std::optional<mapping::CellIndex> goal_cell;
  Vec2f goal_xz = request.goal_xz;
  size_t next = 0;
  // at most a few turns a forward step; the loop also ends on the budget
  for (int guard = 0; guard < 400; ++guard) {
    if (body.actions_left() <= 1) {  // keep one action for subtask_stop
      result.status = WalkResult::Status::out_of_actions;
      return result;
    }
    if (forward_since_plan >= kForwardStepsBetweenReplans) {
      world_->refresh(pose);
      const mapping::GridPlanner& planner = world_->planner();
      goal_cell = planner.nearest_reachable_cell(request.goal_xz, request.projection_max_m);
      if (!goal_cell && world_->forget_blocked_near(pose.position_m, kBumpRecoveryRadiusM) > 0) {
        // the bumps around the body may wall it in: forget them and plan again
        world_->refresh(pose);
        goal_cell = world_->planner().nearest_reachable_cell(request.goal_xz, request.projection_max_m);
      }
      if (!goal_cell) {
        result.status = WalkResult::Status::unreachable;
        return result;
      }
      const mapping::GridPlanner& planned = world_->planner();
      goal_xz = planned.grid().center_xz(*goal_cell);
      waypoints = planned.path_to(*goal_cell);
      next = 0;
      forward_since_plan = 0;
    }
    const Vec2f here = xz(pose.position_m);
    if ((goal_xz - here).norm() <= request.arrive_distance_m) {
      result.status = WalkResult::Status::arrived;
      return result;
    }
    if (result.travelled_m >= request.horizon_m) {
      result.status = WalkResult::Status::horizon;
      return result;
    }
    while (next < waypoints.size() && (waypoints[next] - here).norm() < kWaypointReachedM) ++next;
    if (next >= waypoints.size()) {
      // on the goal cell's path end but not within arrive distance: head for the goal itself
      waypoints.push_back(goal_xz);
    }
    const Vec2f target = waypoints[next];
    const double diff = wrap_deg(yaw_toward_deg(here, target) - pose.yaw_deg);
    Observation obs;
    if (std::abs(diff) > config_.heading_tolerance_deg) {
      obs = body.execute(diff > 0 ? Action::turn_left : Action::turn_right);
      ++result.actions;
      world_->integrate_motion(obs);
      pose = obs.pose;
      result.pose = pose;
      continue;
    }
    obs = body.execute(Action::move_forward);
    ++result.actions;
    world_->integrate_motion(obs);
    const double moved = (obs.pose.position_m - pose.position_m).norm();
    if (moved >= 1e-3) {
      // a step that met a wall may still have moved some of the way
      result.travelled_m += moved;
      result.path.push_back(obs.pose.position_m);
    }
    if (obs.collided || moved < 1e-3) {
      // the obstacle is just beyond where the body stopped, not beyond where the step began
      world_->mark_blocked_ahead(obs.pose, 0.3);
      if (++collisions >= kMaxCollisions) {
        result.status = WalkResult::Status::blocked;
        result.pose = obs.pose;
        return result;
      }
      forward_since_plan = kForwardStepsBetweenReplans;
    } else {
      ++forward_since_plan;
    }
    pose = obs.pose;
    result.pose = pose;
  }
  result.status = WalkResult::Status::horizon;
  return result;
}

}  // namespace stegnav::agent
