#pragma once
// Private to src/sim: string pulling of a grid path into a short polyline.
#include <vector>

#include "stegnav/core/geometry.hpp"
#include "stegnav/sim/nav_grid.hpp"

namespace stegnav::sim {

// Smooths `path` (linked nodes, from_m's node first, to_m's node last) into
// waypoints from from_m to to_m: greedy line-of-sight shortcuts, then a
// pattern search moving each corner to the cell centre that shortens the
// polyline while both of its segments stay walkable. An end outside its
// node's column (it was snapped) is joined to that node's centre by a
// straight segment. The ends' y is their node's floor height.
std::vector<Vec3f> smooth_grid_path(const NavGrid& grid, const std::vector<NavNodeId>& path, const Vec3f& from_m,
                                    const Vec3f& to_m);

}  // namespace stegnav::sim
