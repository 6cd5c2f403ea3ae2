#include "stegnav/dataset/action_planner.hpp"

#include <cmath>
#include <limits>
#include <queue>
#include <unordered_map>

namespace stegnav::dataset {
namespace {

constexpr float kUnreached = std::numeric_limits<float>::infinity();
constexpr double kOctileExcess = 1.0824;  // octile / Euclidean length, at most

struct State {
  sim::AgentBody body;
  double cost_m;  // g: metres walked plus turn costs
  int parent;     // index of the state it came from, -1 for the start
  Action action;  // the action from the parent
};

struct Open {
  double f;
  int state;
  bool operator<(const Open& o) const { return f > o.f; }  // a min-queue
};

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

std::vector<std::uint8_t> ActionPlanner::goal_nodes(const std::vector<Vec3f>& goals_m, double radius_m) const {
  std::vector<std::uint8_t> goal(grid_.node_count(), 0);
  const double cell = grid_.config().cell_size_m;
  const int reach = static_cast<int>(std::ceil(radius_m / cell)) + 1;
  for (const Vec3f& g : goals_m) {
    int gx = 0, gz = 0;
    if (!grid_.column_at(g, &gx, &gz)) continue;
    for (int x = std::max(0, gx - reach); x <= std::min(grid_.columns_x() - 1, gx + reach); ++x) {
      for (int z = std::max(0, gz - reach); z <= std::min(grid_.columns_z() - 1, gz + reach); ++z) {
        const auto [first, last] = grid_.column_nodes(x, z);
        for (sim::NavNodeId n = first; n < last; ++n) {
          const Vec3f c = grid_.position_of(n);
          if (std::abs(c.y() - g.y()) <= 0.5f && std::hypot(c.x() - g.x(), c.z() - g.z()) <= radius_m) goal[n] = 1;
        }
      }
    }
  }
  return goal;
}

std::vector<float> ActionPlanner::distance_to_goals(const std::vector<std::uint8_t>& goal) const {
  std::vector<float> distance(grid_.node_count(), kUnreached);
  using Item = std::pair<float, sim::NavNodeId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (sim::NavNodeId n = 0; n < static_cast<sim::NavNodeId>(goal.size()); ++n) {
    if (goal[n]) queue.push({distance[n] = 0.0f, n});
  }
  while (!queue.empty()) {
    const float d = queue.top().first;
    const sim::NavNodeId n = queue.top().second;
    queue.pop();
    if (d > distance[n]) continue;
    grid_.for_each_neighbor(n, [&](sim::NavNodeId m, double step_m) {
      const float through = d + static_cast<float>(step_m);
      if (through < distance[m]) queue.push({distance[m] = through, m});
    });
  }
  return distance;
}

std::optional<std::vector<Action>> ActionPlanner::plan(const sim::AgentBody& body, const std::vector<Vec3f>& goals_m,
                                                       const ActionPlanConfig& config) const {
  const std::vector<std::uint8_t> goal = goal_nodes(goals_m, config.goal_radius_m);
  if (goal[body.node()]) return std::vector<Action>{};
  const std::vector<float> h = distance_to_goals(goal);
  if (h[body.node()] == kUnreached) return std::nullopt;
  const double turn_deg = body.config().turn_deg, start_yaw = body.state().yaw_deg;
  const int headings = std::max(1, static_cast<int>(std::lround(360.0 / turn_deg)));
  const auto key = [&](const sim::AgentBody& b) {
    return static_cast<std::int64_t>(b.node()) * 64 + heading_of(b.state().yaw_deg, start_yaw, turn_deg, headings);
  };
  std::vector<State> states = {{body, 0.0, -1, Action::stop}};
  std::unordered_map<std::int64_t, double> best = {{key(body), 0.0}};
  std::priority_queue<Open> open;
  open.push({h[body.node()] / kOctileExcess, 0});
  for (size_t expanded = 0; !open.empty() && expanded < config.max_expansions; ++expanded) {
    const int s = open.top().state;
    open.pop();
    if (states[s].cost_m > best[key(states[s].body)]) continue;  // a cheaper copy was expanded
    if (goal[states[s].body.node()]) return actions_to(states, s);
    for (Action action : {Action::move_forward, Action::turn_left, Action::turn_right}) {
      sim::AgentBody next = states[s].body;
      const double walked = next.path_length_m();
      const sim::StepOutcome outcome = next.apply(action);
      if (outcome.collided) continue;
      const double cost = states[s].cost_m + (action == Action::move_forward ? next.path_length_m() - walked
                                                                              : config.turn_cost_m);
      const auto [it, fresh] = best.try_emplace(key(next), cost);
      if (!fresh && it->second <= cost) continue;
      if (h[next.node()] == kUnreached) continue;
      it->second = cost;
      states.push_back({next, cost, s, action});
      open.push({cost + h[next.node()] / kOctileExcess, static_cast<int>(states.size()) - 1});
    }
  }
  return std::nullopt;
}

}  // namespace stegnav::dataset
