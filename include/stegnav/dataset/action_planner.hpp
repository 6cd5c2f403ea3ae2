#pragma once
// Shortest action sequences for the agent body: A* over the body's own
// discrete moves (move_forward, turn_left, turn_right), so that a plan is
// exactly what AgentBody will do on the navmesh, stairs and walls included.
// A state is the body after some actions, keyed by its position (5 cm in x
// and z, 0.25 m in height) and heading, one state a key; forward steps cost
// the metres walked, turns turn_cost_m; a forward step that collides is not
// taken. The heuristic is the navmesh geodesic to the nearest goal point
// (the shortest walk there, so never more than the walk the body needs),
// less goal_radius_m; the plan ends where that geodesic is within
// goal_radius_m. Geodesics are cached by position key.
#include <optional>
#include <vector>

#include "stegnav/core/action.hpp"
#include "stegnav/sim/agent_body.hpp"

namespace stegnav::dataset {

struct ActionPlanConfig {
  double goal_radius_m = 0.2;      // how close (geodesic) to a goal point the plan ends (in metres)
  double turn_cost_m = 0.01;       // a turn's cost, as metres walked (only breaks ties)
  size_t max_expansions = 100000;  // states expanded before giving up
};

// The actions (no stop at the end) that bring `body` within goal_radius_m
// of a goal point, stepping on the body's navmesh query; empty when it is
// there already; nullopt when no goal is reachable or the budget runs out.
std::optional<std::vector<Action>> plan_actions(const sim::AgentBody& body, const std::vector<Vec3f>& goals_m,
                                                const ActionPlanConfig& config);

}  // namespace stegnav::dataset
