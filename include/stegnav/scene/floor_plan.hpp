#pragma once
// A procedural floor plan of one or more storeys: on each storey,
// axis-aligned rectangular rooms that tile one rectangular footprint, the
// doors between them, and the walls with their openings, in the x-z plane
// (metres). Storey k's floor is at y = k * storey_height_m. A house of two or
// more storeys has a stair room at the same rectangle on every storey, with a
// U-shaped stair up to the next storey (stairs.hpp).
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "stegnav/core/geometry.hpp"

namespace stegnav::scene {

enum class RoomType { living_room, kitchen, bedroom, bathroom, dining_room, office, hallway, laundry_room, stairs };
std::string to_string(RoomType type);  // "living room", "kitchen", ..., "stairs" (a stairwell)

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
  int storey = 0;     // 0 = ground floor
};

// An opening in the wall between two rooms (or to the outside, room_b = -1).
struct Door {
  int room_a = -1, room_b = -1;
  Vec2f center_xz;     // centre of the opening on the wall's centre line
  bool along_x = true;  // the wall runs along x (the door is crossed along z)
  float width_m = 0.9f;
  int storey = 0;
};

// A straight wall segment on a room edge, split around door openings.
struct WallSegment {
  Vec2f from_xz, to_xz;  // along x or along z
  int room_a = -1, room_b = -1;  // rooms on either side (-1 = outside)
  int storey = 0;
};

struct FloorPlanConfig {
  int min_rooms = 8, max_rooms = 20;         // room count range (a house's, the stair rooms not counted)
  float min_area_m2 = 40, max_area_m2 = 400;  // footprint area range (a storey's; HM3D's: 35-428 m2)
  float min_room_side_m = 2.2f;              // no room narrower than this
  float door_width_m = 0.95f;                // opening width (>= 0.9)
  float extra_door_chance = 0.3f;            // doors beyond the spanning tree
  // chance of 1, 2 and 3 storeys (make_house_plan; normalised); HM3D's val
  // scenes in GOAT-Bench are multi-level in 26 of 36
  std::vector<float> storey_weights = {0.28f, 0.5f, 0.22f};
  void validate() const;
};

struct FloorPlan {
  Rect2 footprint;                 // every storey's
  std::vector<Room> rooms;         // by storey, region ids 0.. across the house
  std::vector<Door> doors;         // a door joins two rooms of its storey
  std::vector<WallSegment> walls;  // already split around the doors
  int storeys = 1;
  float storey_height_m = 0.0f;    // floor to floor (wall height + slab); 0 for one storey
  Rect2 stairwell;                 // the stair rooms' rectangle (storeys > 1)
  std::vector<int> stair_rooms;    // per storey, the region id of its stair room (storeys > 1)
  float floor_y(int storey) const { return static_cast<float>(storey) * storey_height_m; }
  // The storey whose floor is nearest y (clamped to the house's storeys).
  int storey_at(float y) const;
};

// One storey; deterministic for the generator state. Every room is
// reachable through doors.
FloorPlan make_floor_plan(const FloorPlanConfig& config, std::mt19937_64* rng);

// A house of `storeys` (1..3) storeys `storey_height_m` apart: the room
// count drawn from the config is shared out over the storeys (at least two
// a storey besides the stair room); the ground floor holds the living
// room and kitchen, the upper ones bedrooms, bathrooms and offices. On every
// storey the stair room is entered from a hallway below it (z0 side), and
// every room is reachable through doors without passing the stair room.
// One storey is make_floor_plan.
FloorPlan make_house_plan(const FloorPlanConfig& config, int storeys, float storey_height_m, std::mt19937_64* rng);

// The storey count drawn from config.storey_weights.
int draw_storeys(const FloorPlanConfig& config, std::mt19937_64* rng);

// Room of that storey whose rectangle contains p, -1 when none.
int room_at(const FloorPlan& plan, const Vec2f& p_xz, int storey);

}  // namespace stegnav::scene
