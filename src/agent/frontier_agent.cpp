#include "stegnav/agent/frontier_agent.hpp"

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "stegnav/agent/view_geometry.hpp"
#include "stegnav/core/error.hpp"

namespace stegnav::agent {
namespace {
constexpr float kStopDepthM = 2.5f;  // the target is detected within this of the camera
}  // namespace

FrontierAgent::FrontierAgent(StegnavConfig config, RoomPriors priors)
    : config_(std::move(config)), priors_(std::move(priors)) {}

void FrontierAgent::begin_episode(const EpisodeContext& context) {
  episode_ = context;
  world_ = std::make_unique<WorldModel>(config_, priors_);
  follower_ = std::make_unique<GoalFollower>(config_, world_.get());
  episode_step_ = 0;
}

SubtaskOutcome FrontierAgent::run_subtask(const Query& query, Embodiment& body) {
  STEGNAV_CHECK(world_ != nullptr, "run_subtask before begin_episode");
  SubtaskOutcome outcome;
  const int budget = step_budget(config_, episode_.scene_area_m2);
  int step = 0;
  while (step < budget && body.actions_left() > 1) {
    const Observation obs = body.look_around(config_.views_per_step, config_.view_spacing_deg);
    world_->integrate_look_around(obs, episode_step_++);
    world_->refresh(obs.pose);
    last_pose_ = obs.pose;
    ++step;
    DecisionRecord record;
    record.step = step;
    record.prompts = nlohmann::json::array();
    // the nearest detection of the target category, when close enough
    std::optional<Vec3f> target;
    float target_depth = std::numeric_limits<float>::infinity();
    for (const View& view : obs.views) {
      for (const Detection& d : view.detections) {
        if (d.category != query.category) continue;
        const std::optional<float> depth = median_depth_m(view, d);
        if (!depth || *depth > kStopDepthM || *depth >= target_depth) continue;
        if (const auto p = detection_point(view, d)) target = p, target_depth = *depth;
      }
    }
    BodyPose pose = obs.pose;
    if (target) {
      outcome.target_seen = true;
      record.goal = "detection " + query.category;
      record.goal_kind = "object";
      record.goal_has_position = true;
      record.goal_position_m = *target;
      record.goal_box.extend(*target);
      record.goal_category = query.category;
      WalkRequest request{xz(*target), config_.arrive_distance_m, 2.0 * config_.object_horizon_m,
                          config_.goal_projection_max_m};
      const WalkResult walked = follower_->walk(request, body, pose);
      record.travelled_m = walked.travelled_m;
      record.actions = walked.actions;
      record.path = walked.path;
      record.outcome = to_string(walked.status);
      if (walked.status == WalkResult::Status::arrived && body.actions_left() > 0) {
        body.execute(Action::subtask_stop);
        outcome.called_stop = true;
        outcome.stop_reason = "detected";
        outcome.decisions.push_back(record);
        break;
      }
      outcome.decisions.push_back(record);
      continue;
    }
    // else the reachable frontier with the best gain per metre
    const mapping::Frontier* best = nullptr;
    double best_score = -1.0;
    for (const mapping::Frontier& f : world_->frontiers()) {
      if (!f.reachable) continue;
      const double score = f.gain_m2 / (1.0 + f.path_cost_m);
      if (score > best_score) best_score = score, best = &f;
    }
    if (best == nullptr) {
      record.goal = "explore";
      record.goal_kind = "explore";
      Observation last;
      last.pose = pose;
      for (int i = 0; i < 3 && body.actions_left() > 1; ++i) last = body.execute(Action::turn_left), ++record.actions;
      if (body.actions_left() > 1) {
        const Observation stepped = body.execute(Action::move_forward);
        ++record.actions;
        // the blind step is part of the path walked
        const double moved = (stepped.pose.position_m - last.pose.position_m).norm();
        if (moved >= 1e-3) {
          record.travelled_m += moved;
          record.path.push_back(stepped.pose.position_m);
        }
      }
      record.outcome = "explored";
    } else {
      record.goal = cat("Frontier ", best->id.value);
      record.goal_kind = "frontier";
      record.goal_has_position = true;
      record.goal_position_m = Vec3f(best->center_xz_m.x(), pose.position_m.y(), best->center_xz_m.y());
      WalkRequest request{best->approach_xz_m, 0.3, config_.frontier_horizon_m, config_.goal_projection_max_m};
      const WalkResult walked = follower_->walk(request, body, pose);
      record.travelled_m = walked.travelled_m;
      record.actions = walked.actions;
      record.path = walked.path;
      record.outcome = to_string(walked.status);
    }
    outcome.decisions.push_back(std::move(record));
  }
  if (!outcome.called_stop) outcome.stop_reason = step >= budget ? "budget" : "actions";
  outcome.high_level_steps = step;
  return outcome;
}

}  // namespace stegnav::agent
