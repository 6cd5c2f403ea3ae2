#pragma once
// Shortest action sequences for the agent body: A* over the body's own
// discrete moves (move_forward, turn_left, turn_right), so that a plan is
// exactly what AgentBody will do, collisions included. A state is the body
// after some actions, keyed by its nav node and heading (one state a key);
// forward steps cost their length, turns turn_cost_m. The heuristic is a
// multi-source grid distance from the goal nodes, scaled by 1 / 1.083 (the
// octile grid distance over-estimates a straight walk by at most 8.3%).
// A goal node is one whose cell centre lies within goal_radius_m
// (horizontally, at a floor within 0.5 m) of a goal point.
#include <optional>
#include <vector>

#include "stegnav/core/action.hpp"
#include "stegnav/sim/agent_body.hpp"

namespace stegnav::dataset {

struct ActionPlanConfig {
  double goal_radius_m = 0.2;    // how close to a goal point the plan ends (in metres)
  double turn_cost_m = 0.01;     // a turn's cost, as metres walked (only breaks ties)
  size_t max_expansions = 300000;  // states expanded before giving up
};

class ActionPlanner {
 public:
  explicit ActionPlanner(const sim::NavGrid& grid) : grid_(grid) {}

  // The actions (no stop at the end) that bring `body` to a goal node;
  // empty when it stands on one; nullopt when none is found.
  std::optional<std::vector<Action>> plan(const sim::AgentBody& body, const std::vector<Vec3f>& goals_m,
                                          const ActionPlanConfig& config) const;

 private:
  std::vector<std::uint8_t> goal_nodes(const std::vector<Vec3f>& goals_m, double radius_m) const;
  std::vector<float> distance_to_goals(const std::vector<std::uint8_t>& goal) const;

  const sim::NavGrid& grid_;
};

}  // namespace stegnav::dataset
