#pragma once
// A procedural single-storey floor plan: axis-aligned rectangular rooms that
// tile a rectangular footprint, the doors between them, and the walls with
// their openings. Everything in the x-z plane (metres); the floor is y = 0.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "stegnav/core/geometry.hpp"

namespace stegnav::scene {

enum class RoomType { living_room, kitchen, bedroom, bathroom, dining_room, office, hallway, laundry_room };
std::string to_string(RoomType type);  // "living room", "kitchen", ...

// Axis-aligned rectangle in the x-z plane (metres).
struct Rect2 {
  float x0 = 0, z0 = 0, x1 = 0, z1 = 0;
  float width_x() const { return x1 - x0; }
  float depth_z() const { return z1 - z0; }
  float area() const { return width_x() * depth_z(); }
  Vec2f center() const { return {0.5f * (x0 + x1), 0.5f * (z0 + z1)}; }
  bool contains(const Vec2f& p, float margin = 0.0f) const {
    return p.x() >= x0 + margin && p.x() <= x1 - margin && p.y() >= z0 + margin && p.y() <= z1 - margin;
  }
  bool overlaps(const Rect2& o) const { return x0 < o.x1 && o.x0 < x1 && z0 < o.z1 && o.z0 < z1; }
  Rect2 inflated(float d) const { return {x0 - d, z0 - d, x1 + d, z1 + d}; }
};

struct Room {
  int region_id = 0;  // index in FloorPlan::rooms, written as the semantic region id
  RoomType type = RoomType::living_room;
  Rect2 rect;         // interior floor area, wall centre lines on its edges
};

// An opening in the wall between two rooms (or to the outside, room_b = -1).
struct Door {
  int room_a = -1, room_b = -1;
  Vec2f center_xz;     // centre of the opening on the wall's centre line
  bool along_x = true;  // the wall runs along x (the door is crossed along z)
  float width_m = 0.9f;
};

// A straight wall segment on a room edge, split around door openings.
struct WallSegment {
  Vec2f from_xz, to_xz;  // along x or along z
  int room_a = -1, room_b = -1;  // rooms on either side (-1 = outside)
};

struct FloorPlanConfig {
  int min_rooms = 3, max_rooms = 12;         // room count range
  float min_area_m2 = 40, max_area_m2 = 250;  // footprint area range
  float min_room_side_m = 2.2f;              // no room narrower than this
  float door_width_m = 0.95f;                // opening width (>= 0.9)
  float extra_door_chance = 0.3f;            // doors beyond the spanning tree
  void validate() const;
};

struct FloorPlan {
  Rect2 footprint;
  std::vector<Room> rooms;
  std::vector<Door> doors;
  std::vector<WallSegment> walls;  // already split around the doors
};

// Deterministic for the generator state. Every room is reachable through doors.
FloorPlan make_floor_plan(const FloorPlanConfig& config, std::mt19937_64* rng);

// Room whose rectangle contains p, -1 when none.
int room_at(const FloorPlan& plan, const Vec2f& p_xz);

}  // namespace stegnav::scene
