#include "stegnav/sim/geodesic.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <utility>

#include "nav_path_smoothing.hpp"

namespace stegnav::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// octile over Euclidean length is at most sqrt(4 - 2 sqrt 2) = 1.0824
constexpr double kOctileBound = 1.0825;

struct QueueItem {
  double priority;  // cost so far plus heuristic
  double cost;
  NavNodeId node;
};
// min-heap on priority; ties to the deeper node, then the lower id (deterministic)
struct Later {
  bool operator()(const QueueItem& a, const QueueItem& b) const {
    if (a.priority != b.priority) return a.priority > b.priority;
    if (a.cost != b.cost) return a.cost < b.cost;
    return a.node > b.node;
  }
};
using Queue = std::priority_queue<QueueItem, std::vector<QueueItem>, Later>;

// Horizontal octile distance between two nodes' cells (in metres): a lower
// bound of every path between them.
double octile_m(const NavGrid& grid, NavNodeId a, NavNodeId b) {
  const int dx = std::abs(grid.column_x(a) - grid.column_x(b));
  const int dz = std::abs(grid.column_z(a) - grid.column_z(b));
  const double cells = std::max(dx, dz) + (std::sqrt(2.0) - 1.0) * std::min(dx, dz);
  return cells * grid.config().cell_size_m * (1.0 - 1e-9);
}

}  // namespace

double polyline_length_m(const std::vector<Vec3f>& points_m) {
  double total = 0.0;
  for (size_t i = 1; i < points_m.size(); ++i) total += (points_m[i] - points_m[i - 1]).cast<double>().norm();
  return total;
}

std::vector<float> grid_distance_field(const NavGrid& grid, NavNodeId source) {
  std::vector<double> cost(grid.node_count(), kInf);
  if (source == kNoNavNode) return std::vector<float>(grid.node_count(), std::numeric_limits<float>::infinity());
  Queue queue;
  cost[source] = 0.0;
  queue.push({0.0, 0.0, source});
  while (!queue.empty()) {
    const QueueItem item = queue.top();
    queue.pop();
    if (item.cost > cost[item.node]) continue;
    grid.for_each_neighbor(item.node, [&](NavNodeId next, double step_m) {
      const double c = item.cost + step_m;
      if (c < cost[next]) {
        cost[next] = c;
        queue.push({c, c, next});
      }
    });
  }
  return std::vector<float>(cost.begin(), cost.end());
}

GeodesicPlanner::GeodesicPlanner(const NavGrid& grid, GeodesicConfig config)
    : grid_(grid), config_(config), cost_(grid.node_count()), parent_(grid.node_count()),
      stamp_(grid.node_count(), 0), closed_(grid.node_count(), 0) {}

NavNodeId GeodesicPlanner::snap(const Vec3f& p_m) const {
  const NavNodeId here = grid_.node_at(p_m, config_.vertical_tolerance_m);
  if (here != kNoNavNode) return here;
  return grid_.snap(p_m, config_.snap_distance_m, config_.vertical_tolerance_m);
}

void GeodesicPlanner::start_query() {
  if (++query_ == 0) {  // the stamp wrapped: forget every stamp
    std::fill(stamp_.begin(), stamp_.end(), 0);
    query_ = 1;
  }
}

double& GeodesicPlanner::cost(NavNodeId n) {
  if (stamp_[n] != query_) {
    stamp_[n] = query_;
    cost_[n] = kInf;
    parent_[n] = kNoNavNode;
    closed_[n] = 0;
  }
  return cost_[n];
}

bool GeodesicPlanner::search(NavNodeId s, NavNodeId g) {
  path_.clear();
  if (grid_.island_of(s) != grid_.island_of(g)) return false;
  start_query();
  Queue queue;
  cost(s) = 0.0;
  queue.push({octile_m(grid_, s, g), 0.0, s});
  while (!queue.empty()) {
    const QueueItem item = queue.top();
    queue.pop();
    cost(item.node);  // stamps the node
    if (closed_[item.node]) continue;
    closed_[item.node] = 1;
    if (item.node == g) {
      trace_path(g);
      return true;
    }
    grid_.for_each_neighbor(item.node, [&](NavNodeId next, double step_m) {
      const double c = item.cost + step_m;
      double& known = cost(next);
      if (closed_[next] || c >= known) return;
      known = c;
      parent_[next] = item.node;
      queue.push({c + octile_m(grid_, next, g), c, next});
    });
  }
  return false;
}

void GeodesicPlanner::trace_path(NavNodeId node) {
  path_.clear();
  for (NavNodeId n = node; n != kNoNavNode; n = parent_[n]) path_.push_back(n);
  std::reverse(path_.begin(), path_.end());
}

std::vector<Vec3f> GeodesicPlanner::shortest_path(const Vec3f& from_m, const Vec3f& to_m) {
  const NavNodeId s = snap(from_m), g = snap(to_m);
  if (s == kNoNavNode || g == kNoNavNode || !search(s, g)) return {};
  return smooth_grid_path(grid_, path_, from_m, to_m);
}

std::optional<double> GeodesicPlanner::distance(const Vec3f& from_m, const Vec3f& to_m) {
  const std::vector<Vec3f> path = shortest_path(from_m, to_m);
  if (path.empty()) return std::nullopt;
  return polyline_length_m(path);
}

std::optional<double> GeodesicPlanner::distance_to_nearest(const Vec3f& from_m, const std::vector<Vec3f>& targets,
                                                           size_t* nearest_index) {
  const NavNodeId s = snap(from_m);
  if (s == kNoNavNode) return std::nullopt;
  // snapped targets on the start's island, sorted by node for lookup
  std::vector<std::pair<NavNodeId, size_t>> wanted;
  for (size_t i = 0; i < targets.size(); ++i) {
    const NavNodeId t = snap(targets[i]);
    if (t != kNoNavNode && grid_.island_of(t) == grid_.island_of(s)) wanted.emplace_back(t, i);
  }
  if (wanted.empty()) return std::nullopt;
  std::sort(wanted.begin(), wanted.end());

  // Dijkstra until no unsettled target can beat the nearest one found
  const double slack_m = 4.0 * grid_.config().cell_size_m;
  std::vector<std::pair<double, size_t>> settled;  // (grid distance, target index)
  double best_grid = kInf;
  start_query();
  Queue queue;
  cost(s) = 0.0;
  queue.push({0.0, 0.0, s});
  while (!queue.empty()) {
    const QueueItem item = queue.top();
    queue.pop();
    cost(item.node);
    if (closed_[item.node]) continue;
    if (item.cost > kOctileBound * best_grid + slack_m) break;
    closed_[item.node] = 1;
    auto hit = std::lower_bound(wanted.begin(), wanted.end(), std::make_pair(item.node, size_t{0}));
    for (; hit != wanted.end() && hit->first == item.node; ++hit) {
      settled.emplace_back(item.cost, hit->second);
      best_grid = std::min(best_grid, item.cost);
    }
    grid_.for_each_neighbor(item.node, [&](NavNodeId next, double step_m) {
      const double c = item.cost + step_m;
      double& known = cost(next);
      if (closed_[next] || c >= known) return;
      known = c;
      parent_[next] = item.node;
      queue.push({c, c, next});
    });
  }
  if (settled.empty()) return std::nullopt;

  // smooth the candidates nearest first while they can still win
  std::sort(settled.begin(), settled.end());
  double best = kInf;
  size_t best_index = settled.front().second;
  for (const auto& [grid_m, index] : settled) {
    if (grid_m > kOctileBound * best + slack_m) break;
    trace_path(snap(targets[index]));
    const double length = polyline_length_m(smooth_grid_path(grid_, path_, from_m, targets[index]));
    if (length < best) best = length, best_index = index;
  }
  if (nearest_index != nullptr) *nearest_index = best_index;
  return best;
}

std::vector<float> GeodesicPlanner::distance_field(const Vec3f& from_m) const {
  return grid_distance_field(grid_, snap(from_m));
}

}  // namespace stegnav::sim
