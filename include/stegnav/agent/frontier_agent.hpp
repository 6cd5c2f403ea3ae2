#pragma once
// A baseline without a VLM: greedy frontier exploration on the agent's own
// map (the reachable frontier with the best gain per metre), stopping when
// the detector reports the target category close by and the body has
// walked up to it. Object-level only: it cannot tell instances apart.
#include <memory>

#include "stegnav/agent/agent_config.hpp"
#include "stegnav/agent/goal_follower.hpp"
#include "stegnav/agent/navigation_agent.hpp"
#include "stegnav/agent/world_model.hpp"

namespace stegnav::agent {

class FrontierAgent : public NavigationAgent {
 public:
  FrontierAgent(StegnavConfig config, RoomPriors priors);
  std::string name() const override { return "frontier"; }
  void begin_episode(const EpisodeContext& context) override;
  SubtaskOutcome run_subtask(const Query& query, Embodiment& body) override;
  RgbImage map_picture(const std::vector<Vec3f>& trajectory_m, const std::optional<Vec3f>& target_m) const override {
    return world_ ? world_->picture(trajectory_m, target_m, last_pose_) : RgbImage();
  }

 private:
  StegnavConfig config_;
  RoomPriors priors_;
  EpisodeContext episode_;
  std::unique_ptr<WorldModel> world_;
  std::unique_ptr<GoalFollower> follower_;
  int episode_step_ = 0;
  BodyPose last_pose_;
};

}  // namespace stegnav::agent
