// The solid boxes of the building: wall segments and door lintels.
#include <cmath>

#include "stegnav/core/error.hpp"
#include "stegnav/scene/house_mesh.hpp"

namespace stegnav::scene {
namespace {

constexpr float kEps_m = 1e-3f;
// a wall end is extended by half the thickness less this, so that the end
// cap sinks into the crossing wall instead of lying in its face
constexpr float kCornerInset_m = 1e-3f;

bool along_x(const WallSegment& wall) { return std::fabs(wall.from_xz.y() - wall.to_xz.y()) < kEps_m; }

// True when the wall line `line` (at constant z for along_x walls) has a door
// opening whose edge is at `along`.
bool at_door_edge(const FloorPlan& plan, int storey, bool wall_along_x, float line, float along) {
  for (const Door& door : plan.doors) {
    if (door.storey != storey || door.along_x != wall_along_x) continue;
    const float door_line = wall_along_x ? door.center_xz.y() : door.center_xz.x();
    const float door_along = wall_along_x ? door.center_xz.x() : door.center_xz.y();
    if (std::fabs(door_line - line) > kEps_m) continue;
    if (std::fabs(std::fabs(along - door_along) - 0.5f * door.width_m) < kEps_m) return true;
  }
  return false;
}

// True when another wall on the same line starts or ends at `along`.
bool continued(const FloorPlan& plan, size_t self, bool wall_along_x, float line, float along) {
  for (size_t w = 0; w < plan.walls.size(); ++w) {
    const WallSegment& other = plan.walls[w];
    if (w == self || other.storey != plan.walls[self].storey || along_x(other) != wall_along_x) continue;
    const float other_line = wall_along_x ? other.from_xz.y() : other.from_xz.x();
    if (std::fabs(other_line - line) > kEps_m) continue;
    const float a = wall_along_x ? other.from_xz.x() : other.from_xz.y();
    const float b = wall_along_x ? other.to_xz.x() : other.to_xz.y();
    if (std::fabs(a - along) < kEps_m || std::fabs(b - along) < kEps_m) return true;
  }
  return false;
}

Box3f make_box(bool box_along_x, float line, float from, float to, float half_thickness, float y0, float y1) {
  Box3f box;
  if (box_along_x) {
    box.min_m = Vec3f(from, y0, line - half_thickness);
    box.max_m = Vec3f(to, y1, line + half_thickness);
  } else {
    box.min_m = Vec3f(line - half_thickness, y0, from);
    box.max_m = Vec3f(line + half_thickness, y1, to);
  }
  return box;
}

}  // namespace

void HouseMeshConfig::validate() const {
  if (!(wall_thickness_m > 0.0f && wall_thickness_m <= 0.5f)) {
    throw Error(cat("house mesh: wall_thickness_m = ", wall_thickness_m, ": must be in (0, 0.5]"));
  }
  if (!(door_height_m >= 1.5f && door_height_m <= 5.0f)) {
    throw Error(cat("house mesh: door_height_m = ", door_height_m, ": must be in [1.5, 5]"));
  }
  if (!(wall_height_m > door_height_m && wall_height_m <= 10.0f)) {
    throw Error(cat("house mesh: wall_height_m = ", wall_height_m, ": must be in (door_height_m = ",
                    door_height_m, ", 10]"));
  }
  if (!(floor_thickness_m > 0.0f && floor_thickness_m <= 1.0f)) {
    throw Error(cat("house mesh: floor_thickness_m = ", floor_thickness_m, ": must be in (0, 1]"));
  }
}

std::vector<StructureBox> structure_boxes(const FloorPlan& plan, const HouseMeshConfig& config) {
  const float half = 0.5f * config.wall_thickness_m;
  std::vector<StructureBox> boxes;
  for (size_t w = 0; w < plan.walls.size(); ++w) {
    const WallSegment& wall = plan.walls[w];
    const bool ax = along_x(wall);
    const float line = ax ? wall.from_xz.y() : wall.from_xz.x();
    float from = ax ? wall.from_xz.x() : wall.from_xz.y();
    float to = ax ? wall.to_xz.x() : wall.to_xz.y();
    if (from > to) std::swap(from, to);
    // close corners, but keep door openings their full width and do not
    // overlap a collinear neighbour
    auto extension = [&](float end) {
      return at_door_edge(plan, wall.storey, ax, line, end) || continued(plan, w, ax, line, end) ? 0.0f
                                                                                                 : half - kCornerInset_m;
    };
    const float lo = from - extension(from), hi = to + extension(to);
    // above the ground, walls reach down through the slab to the walls below
    const float y = plan.floor_y(wall.storey);
    const float y0 = wall.storey > 0 ? y - config.floor_thickness_m : y;
    boxes.push_back(StructureBox{make_box(ax, line, lo, hi, half, y0, y + config.wall_height_m), static_cast<int>(w), -1});
  }
  for (size_t d = 0; d < plan.doors.size(); ++d) {
    const Door& door = plan.doors[d];
    const float line = door.along_x ? door.center_xz.y() : door.center_xz.x();
    const float along = door.along_x ? door.center_xz.x() : door.center_xz.y();
    const float y = plan.floor_y(door.storey);
    const Box3f box = make_box(door.along_x, line, along - 0.5f * door.width_m, along + 0.5f * door.width_m, half,
                               y + config.door_height_m, y + config.wall_height_m);
    boxes.push_back(StructureBox{box, -1, static_cast<int>(d)});
  }
  return boxes;
}

}  // namespace stegnav::scene
