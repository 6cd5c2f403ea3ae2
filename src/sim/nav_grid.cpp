// Queries on a built NavGrid: point lookup, snapping, neighbours and the
// segment walk used for string pulling and collisions. (The build itself is
// in nav_grid_builder.cpp.)
#include "stegnav/sim/nav_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stegnav::sim {
namespace {

void require_nav(bool ok, const char* field, double value, const char* range) {
  if (!ok) throw Error(cat("nav.", field, " = ", value, ": must be in ", range));
}

}  // namespace

void NavGridConfig::validate() const {
  require_nav(cell_size_m > 0.0 && cell_size_m <= 1.0, "cell_size_m", cell_size_m, "(0, 1]");
  require_nav(agent_radius_m >= 0.0 && agent_radius_m <= 5.0, "agent_radius_m", agent_radius_m, "[0, 5]");
  require_nav(agent_height_m > 0.0 && agent_height_m <= 10.0, "agent_height_m", agent_height_m, "(0, 10]");
  if (!(max_climb_m >= 0.0 && max_climb_m < 0.5 * agent_height_m)) {
    throw Error(cat("nav.max_climb_m = ", max_climb_m, ": must be in [0, agent_height_m / 2) = [0, ",
                    0.5 * agent_height_m, ")"));
  }
  require_nav(max_slope_deg >= 0.0 && max_slope_deg < 90.0, "max_slope_deg", max_slope_deg, "[0, 90)");
}

bool NavGrid::column_at(const Vec3f& p_m, int* column_x, int* column_z) const {
  const double u = (p_m.x() - origin_xz_.x()) / config_.cell_size_m;
  const double w = (p_m.z() - origin_xz_.y()) / config_.cell_size_m;
  if (!(u >= 0.0 && w >= 0.0 && u < size_x_ && w < size_z_)) return false;
  *column_x = std::min(static_cast<int>(u), size_x_ - 1);
  *column_z = std::min(static_cast<int>(w), size_z_ - 1);
  return true;
}

std::pair<NavNodeId, NavNodeId> NavGrid::column_nodes(int column_x, int column_z) const {
  STEGNAV_CHECK(column_x >= 0 && column_x < size_x_ && column_z >= 0 && column_z < size_z_,
                "column outside the grid");
  const size_t c = static_cast<size_t>(column_z) * size_x_ + column_x;
  return {column_first_[c], column_first_[c + 1]};
}

NavNodeId NavGrid::node_at(const Vec3f& p_m, double vertical_tolerance_m) const {
  int x = 0, z = 0;
  if (!column_at(p_m, &x, &z)) return kNoNavNode;
  // the level nearest in height within the tolerance
  const auto [first, last] = column_nodes(x, z);
  NavNodeId best = kNoNavNode;
  double best_dy = vertical_tolerance_m;
  for (NavNodeId n = first; n < last; ++n) {
    const double dy = std::abs(node_height_m_[n] - p_m.y());
    if (dy <= best_dy) {
      best = n;
      best_dy = dy;
    }
  }
  return best;
}

NavNodeId NavGrid::snap(const Vec3f& p_m, double max_distance_m, double vertical_tolerance_m) const {
  // the cell containing p has the nearest centre of all (and agrees with node_at)
  const NavNodeId here = node_at(p_m, vertical_tolerance_m);
  if (here != kNoNavNode) {
    const Vec3f centre = position_of(here);
    if (Vec2f(centre.x() - p_m.x(), centre.z() - p_m.z()).norm() <= max_distance_m) return here;
  }
  const double cell = config_.cell_size_m;
  const double u = (p_m.x() - origin_xz_.x()) / cell;
  const double w = (p_m.z() - origin_xz_.y()) / cell;
  const int cx = static_cast<int>(std::floor(u));
  const int cz = static_cast<int>(std::floor(w));
  const int max_ring = static_cast<int>(std::ceil(max_distance_m / cell)) + 1;
  NavNodeId best = kNoNavNode;
  double best_d2 = max_distance_m * max_distance_m;
  // rings of growing Chebyshev radius; a ring's centres are at least
  // (ring - 1) cells away, so stop once that exceeds the best found
  for (int ring = 0; ring <= max_ring; ++ring) {
    const double ring_min_m = std::max(0, ring - 1) * cell;
    if (best != kNoNavNode && ring_min_m * ring_min_m > best_d2) break;
    if (ring_min_m > max_distance_m) break;
    for (int z = cz - ring; z <= cz + ring; ++z) {
      if (z < 0 || z >= size_z_) continue;
      const bool edge_row = (z == cz - ring || z == cz + ring);
      for (int x = cx - ring; x <= cx + ring; x += (edge_row || ring == 0) ? 1 : 2 * ring) {
        if (x < 0 || x >= size_x_) continue;
        const double dx = (x + 0.5 - u) * cell, dz = (z + 0.5 - w) * cell;
        const double d2 = dx * dx + dz * dz;
        if (d2 > best_d2) continue;
        const auto [first, last] = column_nodes(x, z);
        NavNodeId level = kNoNavNode;
        double level_dy = vertical_tolerance_m;
        for (NavNodeId n = first; n < last; ++n) {
          const double dy = std::abs(node_height_m_[n] - p_m.y());
          if (dy <= level_dy) {
            level = n;
            level_dy = dy;
          }
        }
        if (level == kNoNavNode) continue;
        // ties go to the lower node id, so the answer is deterministic
        if (best == kNoNavNode || d2 < best_d2 || level < best) {
          best = level;
          best_d2 = d2;
        }
      }
    }
  }
  return best;
}

Vec3f NavGrid::position_of(NavNodeId node) const {
  const double cell = config_.cell_size_m;
  return Vec3f(static_cast<float>(origin_xz_.x() + (column_x(node) + 0.5) * cell), node_height_m_[node],
               static_cast<float>(origin_xz_.y() + (column_z(node) + 0.5) * cell));
}

NavNodeId NavGrid::neighbor(NavNodeId node, int k) const {
  if (!linked(node, k)) return kNoNavNode;
  const int x = column_x(node) + kNeighborDx[k];
  const int z = column_z(node) + kNeighborDz[k];
  const auto [first, last] = column_nodes(x, z);
  // levels of one column are at least agent_height_m apart and max_climb_m is
  // below half of it, so at most one level is within the climb
  for (NavNodeId n = first; n < last; ++n) {
    if (std::abs(node_height_m_[n] - node_height_m_[node]) <= config_.max_climb_m + 1e-6) return n;
  }
  STEGNAV_CHECK(false, "nav grid link without a matching neighbour level");
  return kNoNavNode;
}

NavNodeId NavGrid::walk_segment(NavNodeId from, const Vec3f& from_m, const Vec3f& to_m) const {
  int x = 0, z = 0, end_x = 0, end_z = 0;
  if (from == kNoNavNode || !column_at(from_m, &x, &z) || !column_at(to_m, &end_x, &end_z)) return kNoNavNode;
  if (x != column_x(from) || z != column_z(from)) return kNoNavNode;
  // Amanatides-Woo traversal in cell units; a crossing exactly through a
  // cell corner takes the diagonal link
  const double cell = config_.cell_size_m;
  const double u0 = (from_m.x() - origin_xz_.x()) / cell, w0 = (from_m.z() - origin_xz_.y()) / cell;
  const double du = (to_m.x() - from_m.x()) / cell, dw = (to_m.z() - from_m.z()) / cell;
  const double inf = std::numeric_limits<double>::infinity();
  const int step_x = du > 0 ? 1 : (du < 0 ? -1 : 0);
  const int step_z = dw > 0 ? 1 : (dw < 0 ? -1 : 0);
  const double delta_x = step_x != 0 ? 1.0 / std::abs(du) : inf;
  const double delta_z = step_z != 0 ? 1.0 / std::abs(dw) : inf;
  double t_x = step_x > 0 ? (x + 1 - u0) * delta_x : (step_x < 0 ? (u0 - x) * delta_x : inf);
  double t_z = step_z > 0 ? (z + 1 - w0) * delta_z : (step_z < 0 ? (w0 - z) * delta_z : inf);
  NavNodeId node = from;
  const int max_steps = std::abs(end_x - x) + std::abs(end_z - z) + 2;
  for (int steps = 0; (x != end_x || z != end_z); ++steps) {
    if (steps > max_steps) return kNoNavNode;  // rounding left the line; be safe
    int dx = 0, dz = 0;
    if (std::abs(t_x - t_z) < 1e-9) {
      dx = step_x, dz = step_z;
      t_x += delta_x, t_z += delta_z;
    } else if (t_x < t_z) {
      dx = step_x;
      t_x += delta_x;
    } else {
      dz = step_z;
      t_z += delta_z;
    }
    int k = 0;
    while (kNeighborDx[k] != dx || kNeighborDz[k] != dz) ++k;
    node = neighbor(node, k);
    if (node == kNoNavNode) return kNoNavNode;
    x += dx, z += dz;
  }
  return node;
}

}  // namespace stegnav::sim
