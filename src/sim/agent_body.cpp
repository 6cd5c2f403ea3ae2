#include "stegnav/sim/agent_body.hpp"

#include <algorithm>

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

AgentBody::AgentBody(const NavGrid& grid, AgentBodyConfig config, AgentState start)
    : grid_(grid), config_(config), state_(start) {
  config_.validate();
  node_ = grid_.node_at(start.position_m, kStartTolerance_m);
  if (node_ == kNoNavNode) {
    const Vec3f& p = start.position_m;
    throw Error(cat(grid_.scene_name(), ": agent start (", p.x(), ", ", p.y(), ", ", p.z(),
                    ") is not on the navigable grid (no floor within ", kStartTolerance_m,
                    " m of it in its cell; snap it with NavGrid::snap first)"));
  }
  state_.position_m.y() = grid_.floor_height_m(node_);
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
  // no sliding: the whole straight step must be walkable, else stay put
  const Vec3f target = state_.position_m + static_cast<float>(config_.forward_step_m) *
                                               heading_from_yaw_deg(state_.yaw_deg);
  const NavNodeId reached = grid_.walk_segment(node_, state_.position_m, target);
  if (reached == kNoNavNode) {
    ++collision_count_;
    return {false, true};
  }
  // the feet follow the floor of the cell reached
  const Vec3f next(target.x(), grid_.floor_height_m(reached), target.z());
  path_length_m_ += (next - state_.position_m).norm();
  state_.position_m = next;
  node_ = reached;
  return {true, false};
}

CameraPose AgentBody::camera_pose() const {
  CameraPose pose;
  pose.position_m = state_.position_m + Vec3f(0.0f, static_cast<float>(config_.sensor_height_m), 0.0f);
  pose.yaw_deg = state_.yaw_deg;
  pose.pitch_deg = state_.pitch_deg;
  return pose;
}

}  // namespace stegnav::sim
