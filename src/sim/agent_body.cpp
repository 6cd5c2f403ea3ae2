#include "stegnav/sim/agent_body.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "stegnav/core/error.hpp"

namespace stegnav::sim {
namespace {

constexpr double kStartTolerance_m = 0.5;

void require_body(bool ok, const char* field, double value, const char* range) {
  if (!ok) throw Error(cat("body.", field, " = ", value, ": must be in ", range));
}

}  // namespace

void AgentBodyConfig::validate() const {
  require_body(forward_step_m > 0.0 && forward_step_m <= 10.0, "forward_step_m", forward_step_m, "(0, 10]");
  require_body(turn_deg > 0.0 && turn_deg <= 180.0, "turn_deg", turn_deg, "(0, 180]");
  require_body(tilt_deg > 0.0 && tilt_deg <= 90.0, "tilt_deg", tilt_deg, "(0, 90]");
  require_body(sensor_height_m >= 0.0 && sensor_height_m <= 10.0, "sensor_height_m", sensor_height_m, "[0, 10]");
  require_body(min_pitch_deg >= -90.0 && min_pitch_deg <= 0.0, "min_pitch_deg", min_pitch_deg, "[-90, 0]");
  require_body(max_pitch_deg >= 0.0 && max_pitch_deg <= 90.0, "max_pitch_deg", max_pitch_deg, "[0, 90]");
}

AgentBody::AgentBody(NavMeshQuery* navmesh, AgentBodyConfig config, AgentState start)
    : navmesh_(navmesh), config_(config), state_(start) {
  STEGNAV_CHECK(navmesh_ != nullptr, "AgentBody needs a navmesh query");
  config_.validate();
  const Vec3f& p = start.position_m;
  const std::optional<Vec3f> snapped = navmesh_->snap_point(p);
  const bool near = snapped && std::abs(snapped->y() - p.y()) <= kStartTolerance_m &&
                    std::hypot(snapped->x() - p.x(), snapped->z() - p.z()) <= kStartTolerance_m;
  if (!near) {
    throw Error(cat("agent start (", p.x(), ", ", p.y(), ", ", p.z(), ") is not on the navmesh (no navigable point within ",
                    kStartTolerance_m, " m of it)"));
  }
  state_.position_m = *snapped;
  state_.yaw_deg = wrap_deg(state_.yaw_deg);
  state_.pitch_deg = std::clamp(state_.pitch_deg, config_.min_pitch_deg, config_.max_pitch_deg);
}

StepOutcome AgentBody::apply(Action action) {
  ++step_count_;
  switch (action) {
    case Action::move_forward:
      return move_forward();
    case Action::turn_left:
      state_.yaw_deg = wrap_deg(state_.yaw_deg + config_.turn_deg);
      return {};
    case Action::turn_right:
      state_.yaw_deg = wrap_deg(state_.yaw_deg - config_.turn_deg);
      return {};
    case Action::look_up:
      state_.pitch_deg = std::min(state_.pitch_deg + config_.tilt_deg, config_.max_pitch_deg);
      return {};
    case Action::look_down:
      state_.pitch_deg = std::max(state_.pitch_deg - config_.tilt_deg, config_.min_pitch_deg);
      return {};
    case Action::stop:
    case Action::subtask_stop:
      return {};
  }
  STEGNAV_CHECK(false, "unhandled action");
  return {};
}

StepOutcome AgentBody::move_forward() {
  // the step is asked along the floor plane at the feet' height, as Habitat's
  // move_forward translates the body; the navmesh puts the end on its surface
  const Vec3f target = state_.position_m + static_cast<float>(config_.forward_step_m) *
                                               heading_from_yaw_deg(state_.yaw_deg);
  const NavStep step = navmesh_->try_step(state_.position_m, target, config_.allow_sliding);
  const double moved_m = (step.position_m - state_.position_m).norm();
  if (step.collided) ++collision_count_;
  path_length_m_ += moved_m;
  state_.position_m = step.position_m;
  return {moved_m > 0.0, step.collided};
}

CameraPose AgentBody::camera_pose() const {
  CameraPose pose;
  pose.position_m = state_.position_m + Vec3f(0.0f, static_cast<float>(config_.sensor_height_m), 0.0f);
  pose.yaw_deg = state_.yaw_deg;
  pose.pitch_deg = state_.pitch_deg;
  return pose;
}

}  // namespace stegnav::sim
