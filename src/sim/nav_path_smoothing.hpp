#pragma once
// Private to src/sim: string pulling of a grid path into a short polyline.
#include <vector>

#include "stegnav/core/geometry.hpp"
#include "stegnav/sim/nav_grid.hpp"

namespace stegnav::sim {

// A point of a path on the grid.
struct PathWaypoint {
  NavNodeId node = kNoNavNode;  // kNoNavNode: an end off the grid, joined to the next by its snap
  Vec3f pos_m = Vec3f::Zero();  // lies in the column of `node`
  bool fixed = false;           // ends stay where they are
};

// True when the straight segment a -> b is walkable and ends on b's node.
inline bool waypoint_sees(const NavGrid& grid, const PathWaypoint& a, const PathWaypoint& b) {
  return grid.walk_segment(a.node, a.pos_m, b.pos_m) == b.node;
}

// The last refinement (nav_path_corners.cpp): the shortest path from the
// first to the last waypoint with a node, over a small visibility graph of
// the current waypoints and the convex corners of the navigable cells near
// each interior waypoint. Never longer than the input.
void wrap_convex_corners(const NavGrid& grid, std::vector<PathWaypoint>* path);

// Smooths `path` (linked nodes, from_m's node first, to_m's node last) into
// waypoints from from_m to to_m: greedy line-of-sight shortcuts, then a
// pattern search moving each corner to the cell centre that shortens the
// polyline while both of its segments stay walkable. An end outside its
// node's column (it was snapped) is joined to that node's centre by a
// straight segment. The ends' y is their node's floor height.
std::vector<Vec3f> smooth_grid_path(const NavGrid& grid, const std::vector<NavNodeId>& path, const Vec3f& from_m,
                                    const Vec3f& to_m);

}  // namespace stegnav::sim
