#pragma once
// Geodesic (shortest walkable) distances and paths on a NavGrid.
//
// Method (docs/navigation.md): A* or Dijkstra on the 8-connected node graph
// with octile step lengths, then string pulling: line-of-sight shortcuts
// over the grid path (NavGrid::segment_walkable) and a local search that
// slides each corner to the cell centre giving the shortest polyline. The
// smoothed length approaches the Euclidean shortest path of the agent's
// centre through the eroded free space; the raw grid length over-estimates
// it by at most ~8.3% (octile vs Euclidean).
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "stegnav/core/geometry.hpp"
#include "stegnav/sim/nav_grid.hpp"

namespace stegnav::sim {

struct GeodesicConfig {
  // an end point counts as navigable when a node lies within this horizontal
  // distance (in metres) of it, at a floor within vertical_tolerance_m
  double snap_distance_m = 0.1;
  double vertical_tolerance_m = 0.5;  // feet height vs floor height (in metres)
};

// Grid (octile, unsmoothed) distance in metres from `source` to every node:
// one Dijkstra over the whole grid; infinity where unreachable. Thread-safe.
std::vector<float> grid_distance_field(const NavGrid& grid, NavNodeId source);

// Not thread-safe: a planner keeps scratch buffers sized to the grid between
// queries (about 20 bytes a node). Use one planner per thread; the NavGrid
// itself is shared read-only and must outlive the planner.
class GeodesicPlanner {
 public:
  explicit GeodesicPlanner(const NavGrid& grid, GeodesicConfig config = {});

  const NavGrid& grid() const { return grid_; }
  // The node an end point snaps to, or kNoNavNode when it is not navigable.
  NavNodeId snap(const Vec3f& p_m) const;

  // Smoothed shortest-path length (in metres); nullopt when an end is not
  // navigable or the ends are not connected.
  std::optional<double> distance(const Vec3f& from_m, const Vec3f& to_m);
  // The shortest smoothed distance to any of `targets` (non-navigable targets
  // are skipped); *nearest_index receives the index of that target. One
  // Dijkstra from `from`, then every target whose grid distance is within
  // the octile bound of the best is smoothed and compared.
  std::optional<double> distance_to_nearest(const Vec3f& from_m, const std::vector<Vec3f>& targets,
                                            size_t* nearest_index = nullptr);
  // Waypoints from `from` to `to`, both included (their y set to the floor),
  // empty when unreachable. Consecutive waypoints are mutually walkable.
  std::vector<Vec3f> shortest_path(const Vec3f& from_m, const Vec3f& to_m);

  // Grid distance field from a point (see grid_distance_field); all
  // infinity when `from` is not navigable.
  std::vector<float> distance_field(const Vec3f& from_m) const;

 private:
  // A* from s to g; fills path_ (s first) and returns false when unreachable.
  bool search(NavNodeId s, NavNodeId g);
  // Grid path to `node` through parent_ after a search or Dijkstra.
  void trace_path(NavNodeId node);
  void start_query();
  double& cost(NavNodeId n);

  const NavGrid& grid_;
  GeodesicConfig config_;
  // scratch, valid for nodes whose stamp_ equals query_
  std::vector<double> cost_;
  std::vector<NavNodeId> parent_;
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint8_t> closed_;
  std::uint32_t query_ = 0;
  std::vector<NavNodeId> path_;
};

// Length (in metres) of a polyline.
double polyline_length_m(const std::vector<Vec3f>& points_m);

}  // namespace stegnav::sim
