#pragma once
// The oracle: an upper bound, not an agent. It is told the subtask's goal
// view points (ground truth) and walks the shortest action sequence there
// (dataset::plan_actions, A* over the body's own actions on the navmesh), then stops. It
// lives in the evaluation stage because it reads ground truth; its results
// are labelled agent "oracle" everywhere.
#include <vector>

#include "stegnav/agent/navigation_agent.hpp"
#include "stegnav/dataset/action_planner.hpp"
#include "stegnav/sim/simulator.hpp"

namespace stegnav::eval {

class OracleAgent : public agent::NavigationAgent {
 public:
  // `simulator` is the episode's (the oracle reads the body's true state).
  explicit OracleAgent(double stop_distance_m = 0.2) : stop_distance_m_(stop_distance_m) {}

  std::string name() const override { return "oracle"; }
  void begin_episode(const agent::EpisodeContext& context) override { (void)context; }
  // The ground truth of the next subtask; the runner calls it before run_subtask.
  void prepare(const sim::Simulator* simulator, std::vector<Vec3f> goals_m) {
    simulator_ = simulator;
    goals_m_ = std::move(goals_m);
  }
  agent::SubtaskOutcome run_subtask(const Query& query, agent::Embodiment& body) override;

 private:
  double stop_distance_m_;
  const sim::Simulator* simulator_ = nullptr;
  std::vector<Vec3f> goals_m_;
};

}  // namespace stegnav::eval
