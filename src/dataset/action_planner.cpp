#include "stegnav/dataset/action_planner.hpp"

#include <cmath>
#include <cstdint>
#include <queue>
#include <unordered_map>

namespace stegnav::dataset {
namespace {

constexpr double kKeyCell_m = 0.05;   // x and z
constexpr double kKeyLevel_m = 0.25;  // y

struct State {
  sim::AgentBody body;
  double cost_m;  // g: metres walked plus turn costs
  int parent;     // index of the state it came from, -1 for the start
  Action action;  // the action from the parent
};

struct Open {
  double f, h;
  int state;
  // a min-queue on f; among equal f the state nearer the goal first
  bool operator<(const Open& o) const { return f != o.f ? f > o.f : h > o.h; }
};

std::int64_t position_key(const Vec3f& p) {
  // 21 bits for x and z (+-52 km), 12 for y (+-512 m), wrapping beyond
  const auto cell = [](double v, double size, int bits) {
    return static_cast<std::int64_t>(std::floor(v / size)) & ((std::int64_t{1} << bits) - 1);
  };
  return (cell(p.x(), kKeyCell_m, 21) << 33) | (cell(p.z(), kKeyCell_m, 21) << 12) | cell(p.y(), kKeyLevel_m, 12);
}

// Heading index of a yaw, counted in turns from the start's yaw.
int heading_of(double yaw_deg, double start_yaw_deg, double turn_deg, int headings) {
  const int k = static_cast<int>(std::lround(wrap_deg(yaw_deg - start_yaw_deg) / turn_deg));
  return ((k % headings) + headings) % headings;
}

std::vector<Action> actions_to(const std::vector<State>& states, int last) {
  std::vector<Action> actions;
  for (int s = last; states[s].parent >= 0; s = states[s].parent) actions.push_back(states[s].action);
  return {actions.rbegin(), actions.rend()};
}

}  // namespace

std::optional<std::vector<Action>> plan_actions(const sim::AgentBody& body, const std::vector<Vec3f>& goals_m,
                                                const ActionPlanConfig& config) {
  sim::NavMeshQuery& navmesh = body.navmesh();
  const sim::NavEnds goals = navmesh.snap_ends(goals_m);  // snapped once for every state
  // geodesic to the nearest goal, by position key; infinity when unreachable
  std::unordered_map<std::int64_t, double> geodesic;
  const auto distance_at = [&](const Vec3f& p) {
    const auto [it, fresh] = geodesic.try_emplace(position_key(p), 0.0);
    if (fresh) it->second = navmesh.distance_to_nearest(p, goals).value_or(HUGE_VAL);
    return it->second;
  };
  const double start_distance = distance_at(body.state().position_m);
  if (std::isinf(start_distance)) return std::nullopt;
  if (start_distance <= config.goal_radius_m) return std::vector<Action>{};

  const double turn_deg = body.config().turn_deg, start_yaw = body.state().yaw_deg;
  const int headings = std::max(1, static_cast<int>(std::lround(360.0 / turn_deg)));
  const auto key = [&](const sim::AgentBody& b) {
    return position_key(b.state().position_m) * 64 + heading_of(b.state().yaw_deg, start_yaw, turn_deg, headings);
  };
  const auto heuristic = [&](double distance) { return std::max(0.0, distance - config.goal_radius_m); };
  std::vector<State> states = {{body, 0.0, -1, Action::stop}};
  std::unordered_map<std::int64_t, double> best = {{key(body), 0.0}};
  std::priority_queue<Open> open;
  open.push({heuristic(start_distance), start_distance, 0});
  for (size_t expanded = 0; !open.empty() && expanded < config.max_expansions; ++expanded) {
    const int s = open.top().state;
    open.pop();
    if (states[s].cost_m > best[key(states[s].body)]) continue;  // a cheaper copy was expanded
    if (distance_at(states[s].body.state().position_m) <= config.goal_radius_m) return actions_to(states, s);
    for (Action action : {Action::move_forward, Action::turn_left, Action::turn_right}) {
      sim::AgentBody next = states[s].body;
      const double walked = next.path_length_m();
      const sim::StepOutcome outcome = next.apply(action);
      if (outcome.collided || (action == Action::move_forward && !outcome.moved)) continue;
      const double cost = states[s].cost_m + (action == Action::move_forward ? next.path_length_m() - walked
                                                                              : config.turn_cost_m);
      const auto [it, fresh] = best.try_emplace(key(next), cost);
      if (!fresh && it->second <= cost) continue;
      const double distance = distance_at(next.state().position_m);
      if (std::isinf(distance)) continue;
      it->second = cost;
      states.push_back({next, cost, s, action});
      open.push({cost + heuristic(distance), distance, static_cast<int>(states.size()) - 1});
    }
  }
  return std::nullopt;
}

}  // namespace stegnav::dataset
