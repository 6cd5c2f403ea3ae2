// The last step of path smoothing: let the path wrap the corners of the
// navigable cells themselves. The navigable cells' edges lie half a cell
// beyond their centres, as the true boundary of the free space does on
// average, so a path through cell corners is not biased by the half cell
// that a path through cell centres keeps from every obstacle.
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "nav_path_smoothing.hpp"

namespace stegnav::sim {
namespace {

constexpr int kWindowCells = 4;        // corners are searched this far around each path corner
constexpr double kInsetCells = 1e-3;   // a corner point sits this far inside its free cell

class CornerFinder {
 public:
  explicit CornerFinder(const NavGrid& grid) : grid_(grid), cell_m_(grid.config().cell_size_m) {}

  // The node of column (x, z) within the climb of height_m, or kNoNavNode.
  NavNodeId level_near(int x, int z, float height_m) const {
    if (x < 0 || z < 0 || x >= grid_.columns_x() || z >= grid_.columns_z()) return kNoNavNode;
    const auto [first, last] = grid_.column_nodes(x, z);
    for (NavNodeId n = first; n < last; ++n) {
      if (std::abs(grid_.floor_height_m(n) - height_m) <= grid_.config().max_climb_m + 1e-6) return n;
    }
    return kNoNavNode;
  }

  // Lattice point (i, j), at origin + (i, j) cells, is a convex corner of the
  // obstacles when exactly three of its four cells are navigable; the
  // waypoint sits just inside the free cell diagonally opposite the blocked one.
  bool corner(int i, int j, float height_m, PathWaypoint* out) const {
    int blocked_dx = 0, blocked_dz = 0, free_count = 0;
    for (int dz = -1; dz <= 0; ++dz) {
      for (int dx = -1; dx <= 0; ++dx) {
        if (level_near(i + dx, j + dz, height_m) != kNoNavNode) {
          ++free_count;
        } else {
          blocked_dx = dx, blocked_dz = dz;
        }
      }
    }
    if (free_count != 3) return false;
    const int free_dx = -1 - blocked_dx, free_dz = -1 - blocked_dz;  // offsets of the opposite cell
    const NavNodeId node = level_near(i + free_dx, j + free_dz, height_m);
    const double inset_m = kInsetCells * cell_m_;
    const double x = grid_.origin_xz_m().x() + i * cell_m_ + (free_dx == 0 ? inset_m : -inset_m);
    const double z = grid_.origin_xz_m().y() + j * cell_m_ + (free_dz == 0 ? inset_m : -inset_m);
    *out = {node, Vec3f(static_cast<float>(x), grid_.floor_height_m(node), static_cast<float>(z)), false};
    return true;
  }

 private:
  const NavGrid& grid_;
  double cell_m_;
};

double path_length(const std::vector<PathWaypoint>& points) {
  double total = 0.0;
  for (size_t i = 1; i < points.size(); ++i) total += (points[i].pos_m - points[i - 1].pos_m).norm();
  return total;
}

// Dijkstra over the complete graph of `points` whose edges are the walkable
// segments (tested only when they would shorten a path): the shortest chain
// from points.front() to points[target].
std::vector<PathWaypoint> shortest_chain(const NavGrid& grid, const std::vector<PathWaypoint>& points,
                                         size_t target) {
  const size_t n = points.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<size_t> previous(n, n);
  std::vector<bool> done(n, false);
  dist[0] = 0.0;
  for (;;) {
    size_t u = n;
    for (size_t v = 0; v < n; ++v) {
      if (!done[v] && (u == n || dist[v] < dist[u])) u = v;
    }
    if (u == n || u == target || std::isinf(dist[u])) break;
    done[u] = true;
    for (size_t v = 0; v < n; ++v) {
      if (done[v]) continue;
      const double d = dist[u] + (points[v].pos_m - points[u].pos_m).norm();
      if (d < dist[v] - 1e-12 && waypoint_sees(grid, points[u], points[v])) {
        dist[v] = d;
        previous[v] = u;
      }
    }
  }
  std::vector<PathWaypoint> chain;
  if (std::isinf(dist[target])) return chain;
  for (size_t v = target; v != n; v = previous[v]) chain.insert(chain.begin(), points[v]);
  return chain;
}

}  // namespace

void wrap_convex_corners(const NavGrid& grid, std::vector<PathWaypoint>* path) {
  std::vector<PathWaypoint>& w = *path;
  // the part between the ends that lie on the grid
  const size_t lo = w.front().node == kNoNavNode ? 1 : 0;
  const size_t hi = w.back().node == kNoNavNode ? w.size() - 2 : w.size() - 1;
  if (hi <= lo + 1) return;  // no corner to move

  // graph points: the current chain (so the result is never longer), then
  // convex corners near its interior waypoints
  std::vector<PathWaypoint> points(w.begin() + static_cast<std::ptrdiff_t>(lo),
                                   w.begin() + static_cast<std::ptrdiff_t>(hi) + 1);
  const size_t chain_size = points.size();
  const CornerFinder finder(grid);
  std::set<std::pair<int, int>> seen;
  for (size_t k = 1; k + 1 < chain_size; ++k) {
    const int cx = grid.column_x(points[k].node), cz = grid.column_z(points[k].node);
    const float height_m = grid.floor_height_m(points[k].node);
    for (int j = cz - kWindowCells + 1; j <= cz + kWindowCells; ++j) {
      for (int i = cx - kWindowCells + 1; i <= cx + kWindowCells; ++i) {
        PathWaypoint corner;
        if (seen.insert({i, j}).second && finder.corner(i, j, height_m, &corner)) points.push_back(corner);
      }
    }
  }
  const std::vector<PathWaypoint> chain = shortest_chain(grid, points, chain_size - 1);
  const std::vector<PathWaypoint> current(w.begin() + static_cast<std::ptrdiff_t>(lo),
                                          w.begin() + static_cast<std::ptrdiff_t>(hi) + 1);
  if (chain.empty() || path_length(chain) >= path_length(current) - 1e-9) return;

  std::vector<PathWaypoint> result(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(lo));
  result.insert(result.end(), chain.begin(), chain.end());
  result.insert(result.end(), w.begin() + static_cast<std::ptrdiff_t>(hi) + 1, w.end());
  w = std::move(result);
}

}  // namespace stegnav::sim
