#pragma once
// The navigable grid: where the agent's cylinder can stand, found from the
// mesh by ray casting (see docs/navigation.md for the method and its error).
//
// The grid covers the scene's bounds in the x-z plane with square cells. A
// column may hold several floor levels (stairs, storeys); each navigable
// (column, level) pair is one node. Nodes are linked 8-connected to
// neighbours whose floor heights differ by at most max_climb_m; a diagonal
// link needs both axis-aligned links around it, so paths never cut corners.
// A built grid is immutable and safe to query from many threads.
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "stegnav/core/error.hpp"
#include "stegnav/core/geometry.hpp"
#include "stegnav/sim/ray_caster.hpp"

namespace stegnav::sim {

struct NavGridConfig {
  double cell_size_m = 0.05;     // grid resolution (in metres), in (0, 1]
  double agent_radius_m = 0.18;  // cylinder radius (in metres), in [0, 5]; GOAT uses 0.17
  double agent_height_m = 1.41;  // cylinder height (in metres), in (0, 10]
  double max_climb_m = 0.10;     // largest step between neighbouring cells (in metres), in [0, height / 2)
  double max_slope_deg = 30.0;   // steepest walkable floor (in degrees), in [0, 90)
  // Throws stegnav::Error naming the bad field, e.g. "nav.cell_size_m = 0: must be in (0, 1]".
  void validate() const;
  // The field list: read, written and compared through it (core/config_fields.hpp).
  template <typename Archive>
  void serialize(Archive* a) {
    a->field("cell_size_m", &cell_size_m);
    a->field("agent_radius_m", &agent_radius_m);
    a->field("agent_height_m", &agent_height_m);
    a->field("max_climb_m", &max_climb_m);
    a->field("max_slope_deg", &max_slope_deg);
  }
};

using NavNodeId = std::int32_t;
constexpr NavNodeId kNoNavNode = -1;

class NavGrid {
 public:
  // Builds the grid by ray casting (TBB threads; the result does not depend
  // on their number). Throws stegnav::Error naming the scene when it has no
  // navigable floor at all.
  static NavGrid build(const RayCaster& caster, const NavGridConfig& config);

  const NavGridConfig& config() const { return config_; }
  const std::string& scene_name() const { return scene_name_; }
  int columns_x() const { return size_x_; }
  int columns_z() const { return size_z_; }
  Vec2f origin_xz_m() const { return origin_xz_; }  // corner (min x, min z) of column (0, 0)
  size_t node_count() const { return node_height_m_.size(); }

  // The column (x, z) containing a world point; false when outside the grid.
  bool column_at(const Vec3f& p_m, int* column_x, int* column_z) const;
  // Nodes of a column as the id range [first, second), lowest floor first.
  std::pair<NavNodeId, NavNodeId> column_nodes(int column_x, int column_z) const;

  // The node under a world point: the column containing (x, z) and the floor
  // level within `vertical_tolerance_m` below or above p.y (the agent's feet).
  NavNodeId node_at(const Vec3f& p_m, double vertical_tolerance_m = 0.5) const;
  bool is_navigable(const Vec3f& p_m, double vertical_tolerance_m = 0.5) const {
    return node_at(p_m, vertical_tolerance_m) != kNoNavNode;
  }
  // The nearest node within max_distance_m (horizontal, to the cell centre)
  // of p at a matching level; kNoNavNode when there is none.
  NavNodeId snap(const Vec3f& p_m, double max_distance_m = 1.0,
                 double vertical_tolerance_m = 0.5) const;

  // Centre of a node's cell at its floor height.
  Vec3f position_of(NavNodeId node) const;
  int column_x(NavNodeId node) const { return node_column_[node] % size_x_; }
  int column_z(NavNodeId node) const { return node_column_[node] / size_x_; }
  float floor_height_m(NavNodeId node) const { return node_height_m_[node]; }
  // Connected component of the node; islands are numbered 0.. by size, largest first.
  int island_of(NavNodeId node) const { return node_island_[node]; }
  int island_count() const { return island_count_; }
  size_t island_size(int island) const { return island_size_[island]; }

  // Calls visit(neighbour, step_m) for each linked neighbour (up to 8); the
  // step length is 3D: cell or diagonal length with the height change.
  template <typename Visit>
  void for_each_neighbor(NavNodeId node, Visit&& visit) const;

  // Follows the straight segment from_m -> to_m over the cells it passes
  // (from_m must lie in the column of `from`), taking one link per cell
  // crossed; returns the node reached in the column of to_m, or kNoNavNode
  // when a cell on the way is not navigable or not linked to the previous one.
  NavNodeId walk_segment(NavNodeId from, const Vec3f& from_m, const Vec3f& to_m) const;
  // True when walk_segment reaches the column of to_m (used for string
  // pulling and collisions).
  bool segment_walkable(NavNodeId from, const Vec3f& from_m, const Vec3f& to_m) const {
    return walk_segment(from, from_m, to_m) != kNoNavNode;
  }

  // Neighbour k's column offset (dx, dz); k = 0..7, axis-aligned first.
  static constexpr int kNeighborDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kNeighborDz[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  // Neighbour k of a node when linked, else kNoNavNode.
  NavNodeId neighbor(NavNodeId node, int k) const;
  bool linked(NavNodeId node, int k) const { return (node_links_[node] >> k) & 1u; }

 private:
  friend class NavGridBuilder;
  NavGrid() = default;

  NavGridConfig config_;
  std::string scene_name_;
  int size_x_ = 0, size_z_ = 0;
  Vec2f origin_xz_ = Vec2f::Zero();
  // Column c = z * size_x + x holds nodes column_first_[c] .. column_first_[c + 1] - 1.
  std::vector<std::int32_t> column_first_;
  std::vector<float> node_height_m_;
  std::vector<std::int32_t> node_column_;
  std::vector<std::uint8_t> node_links_;  // bit k set: linked to neighbour k (kNeighborDx/Dz)
  std::vector<std::int32_t> node_island_;
  std::vector<size_t> island_size_;
  int island_count_ = 0;
};

template <typename Visit>
void NavGrid::for_each_neighbor(NavNodeId node, Visit&& visit) const {
  const std::uint8_t links = node_links_[node];
  if (links == 0) return;
  const double cell_m = config_.cell_size_m;
  const float height_m = node_height_m_[node];
  for (int k = 0; k < 8; ++k) {
    if (((links >> k) & 1u) == 0) continue;
    const NavNodeId other = neighbor(node, k);
    const double flat_m = k < 4 ? cell_m : cell_m * 1.4142135623730951;
    const double rise_m = node_height_m_[other] - height_m;
    visit(other, std::sqrt(flat_m * flat_m + rise_m * rise_m));
  }
}

}  // namespace stegnav::sim
