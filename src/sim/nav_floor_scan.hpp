#pragma once
// Private to src/sim: the ray-casting half of the nav-grid build. Finds, per
// grid column, every floor where the agent's full height fits, and probes
// the agent's cylinder for walls around a floor point.
#include <cstdint>
#include <vector>

#include "stegnav/core/geometry.hpp"
#include "stegnav/sim/nav_grid.hpp"
#include "stegnav/sim/ray_caster.hpp"

namespace stegnav::sim {

// Standable floors of every column of a grid, lowest first.
struct FloorScan {
  int size_x = 0, size_z = 0;
  Vec2f origin_xz_m = Vec2f::Zero();
  // Column c = z * size_x + x holds heights_m[column_first[c] .. column_first[c + 1]).
  std::vector<std::int32_t> column_first;
  std::vector<float> heights_m;
};

// Grid layout over the scene's x-z bounds; throws stegnav::Error for an empty
// scene or one too large for the cell size.
FloorScan make_floor_grid(const SceneAsset& scene, const NavGridConfig& config);

// Casts one vertical ray per column (continued after every hit) and keeps the
// upward-facing surfaces (normal within max_slope_deg of +y, from the
// triangle's winding) whose vertical clearance to the next surface above is
// at least agent_height_m and where that surface faces down (a surface above
// facing up means the floor lies inside a closed solid, e.g. under a wall).
// Parallel over rows, deterministic.
void scan_floors(const RayCaster& caster, const NavGridConfig& config, FloorScan* grid);

// The point where a column's vertical ray runs (the cell centre, nudged off
// the exact centre so rays do not graze mesh edges laid on round coordinates).
Vec3f column_sample_point(const FloorScan& grid, const NavGridConfig& config, int x, int z, float y_m);

// True when no geometry lies within agent_radius_m horizontally of `foot_m`
// in the band (foot + max_climb_m, foot + agent_height_m]: horizontal rays
// along 4 diameters of the disk (8 directions) at heights spaced at most
// 0.2 m apart.
bool cylinder_clear(const RayCaster& caster, const NavGridConfig& config, const Vec3f& foot_m);

}  // namespace stegnav::sim
