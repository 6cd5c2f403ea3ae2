#include "stegnav/agent/world_model.hpp"

#include "stegnav/core/error.hpp"

#include <algorithm>
#include <cmath>

#include "stegnav/mapping/map_picture.hpp"

namespace stegnav::agent {
namespace {
// look-arounds kept: verification uses the last verify_last_steps; Image
// goals the last few
constexpr size_t kKeepSteps = 8;
}  // namespace

WorldModel::WorldModel(const StegnavConfig& config, RoomPriors priors)
    : config_(config), priors_(std::move(priors)), occupancy_(config.occupancy),
      scene_graph_(config.scene_graph) {}

void WorldModel::integrate_look_around(const Observation& observation, int step) {
  floor_y_m_ = observation.pose.position_m.y();
  floor_known_ = true;
  for (const View& view : observation.views) {
    occupancy_.integrate(view, floor_y_m_);
    if (config_.ablation.scene_graph) scene_graph_.integrate(view, step);
  }
  occupancy_.mark_footprint(observation.pose.position_m, static_cast<float>(config_.planner.agent_radius_m));
  recent_steps_.push_back(StepViews{step, observation.pose, observation.views});
  while (recent_steps_.size() > kKeepSteps) recent_steps_.pop_front();
}

void WorldModel::integrate_motion(const Observation& observation) {
  floor_y_m_ = observation.pose.position_m.y();
  floor_known_ = true;
  for (const View& view : observation.views) occupancy_.integrate(view, floor_y_m_);
  occupancy_.mark_footprint(observation.pose.position_m, static_cast<float>(config_.planner.agent_radius_m));
}

void WorldModel::mark_blocked_ahead(const BodyPose& pose, double distance_m) {
  const Vec3f ahead = pose.position_m + heading_from_yaw_deg(pose.yaw_deg) * static_cast<float>(distance_m);
  blocked_points_.emplace_back(ahead.x(), ahead.z());
}

size_t WorldModel::forget_blocked_near(const Vec3f& p_m, double radius_m) {
  const size_t before = blocked_points_.size();
  const Vec2f centre(p_m.x(), p_m.z());
  blocked_points_.erase(std::remove_if(blocked_points_.begin(), blocked_points_.end(),
                                       [&](const Vec2f& b) { return (b - centre).norm() <= radius_m; }),
                        blocked_points_.end());
  return before - blocked_points_.size();
}

void WorldModel::refresh(const BodyPose& pose) {
  grid_ = occupancy_.grid(floor_y_m_);
  if (grid_.empty()) {
    // nothing seen yet: a small grid around the body, all unexplored
    const float r = static_cast<float>(config_.occupancy.resolution_m);
    grid_ = mapping::OccupancyGrid2D(21, 21, r, pose.position_m.x() - 10.5f * r, pose.position_m.z() - 10.5f * r);
  }
  for (const Vec2f& p : blocked_points_) {
    const mapping::CellIndex c = grid_.cell_of(p.x(), p.y());
    if (grid_.contains(c)) grid_.set(c, mapping::Cell::occupied);
  }
  planner_ = std::make_unique<mapping::GridPlanner>(grid_, Vec2f(pose.position_m.x(), pose.position_m.z()),
                                                    config_.planner);
  frontiers_ = mapping::extract_frontiers(*planner_, config_.frontiers, frontiers_);
  if (config_.ablation.scene_graph) {
    rooms_ = mapping::segment_rooms(grid_);
    mapping::label_rooms(scene_graph_.nodes(), priors_, &rooms_);
    scene_graph_.assign_rooms(rooms_);
  }
}

RgbImage WorldModel::picture(const std::vector<Vec3f>& trajectory_m, const std::optional<Vec3f>& target_m,
                             const BodyPose& pose) const {
  mapping::MapPictureContent content;
  content.frontiers = frontiers_;
  for (const mapping::ObjectNode& node : scene_graph_.nodes()) {
    if (node.observations < config_.min_node_observations) continue;
    content.labels.push_back(mapping::MapLabel{node.center(), cat(mapping::to_int(node.id), " ", node.category)});
  }
  content.trajectory_m = trajectory_m;
  content.agent = pose;
  content.target_m = target_m;
  return mapping::draw_map_picture(grid_, content);
}

std::string WorldModel::room_label_at(const Vec3f& p_m) const {
  const auto room = rooms_.room_near(p_m, 1.0f);
  if (!room) return "unknown";
  const std::string& label = rooms_.room(*room).label;
  return label.empty() ? "unknown" : label;
}

}  // namespace stegnav::agent
