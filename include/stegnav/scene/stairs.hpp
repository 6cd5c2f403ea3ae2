#pragma once
// The stairs of a house of several storeys: in the stair room (the same
// rectangle on every storey, FloorPlan::stairwell) a U-shaped stair climbs
// from each storey to the next.
//
// Seen from above, with z growing up the page and the door in the hallway
// wall at z0:
//
//        z1 +---------------------+
//           |       landing       |   at half the storey height
//           +--------+--+---------+
//           | flight |d | flight  |
//           |   A    |i |   B     |   A climbs +z to the landing,
//           |   up   |v |   up    |   B climbs -z from it to the next floor
//  z0 + entry_m -----+--+---------+
//           |     entry zone      |   floor on every storey
//        z0 +------[door]---------+
//           x0                    x1
//
// Every rise is at most kMaxRise_m, so a navmesh whose agent climbs 0.1 m
// (GOAT-Bench's 0.1 m, habitat-sim's default 0.2 m) joins the storeys. On
// storeys above the ground the floor (and below the top storey the ceiling)
// of the stair room covers only the entry zone; the rest is the stairwell.
// On the ground floor the stair is solid down to the floor (no space to walk
// under it); above, each step and the landing are kSlab_m thick, so the
// flights of the storey below keep their headroom.
#include <vector>

#include "stegnav/core/geometry.hpp"
#include "stegnav/scene/floor_plan.hpp"

namespace stegnav::scene {

constexpr float kStairwellWidth_m = 2.5f;  // along x, wall centre line to wall centre line
constexpr float kStairEntry_m = 1.3f;      // the entry zone's depth along z
constexpr float kStairLanding_m = 1.2f;    // the landing's depth along z
constexpr float kStairTread_m = 0.25f;     // each step's depth
constexpr float kMaxRise_m = 0.085f;       // each step's rise is at most this
constexpr float kStairDivider_m = 0.2f;    // the wall between the two flights
constexpr float kSlab_m = 0.2f;            // thickness of steps and landings above the ground floor
constexpr float kRailingHeight_m = 1.0f;   // the top storey's railings round the stairwell

// Rises per flight: the storey height over two flights of at most kMaxRise_m.
int rises_per_flight(float storey_height_m);
// The stair room's depth along z (wall centre lines) for a storey height.
float stairwell_depth_m(float storey_height_m);

struct StairPart {
  enum class Kind { stair, divider, railing };
  Kind kind = Kind::stair;
  int storey = 0;  // the storey the part stands on
  Box3f box_m;
};

// Every box of every stair (steps and landings as Kind::stair, one stair per
// storey but the top one), the dividers and the top storey's railings.
// Empty for one storey.
std::vector<StairPart> stair_parts(const FloorPlan& plan, float wall_thickness_m);

// The part of the stair room that keeps its floor slab on `storey` (the
// whole room on the ground floor, the entry zone above), and the interior
// (inside the wall faces) that keeps its ceiling (the entry zone below the
// top storey, which is closed).
Rect2 stair_room_floor(const FloorPlan& plan, int storey);
Rect2 stair_room_ceiling(const FloorPlan& plan, int storey, float wall_thickness_m);

}  // namespace stegnav::scene
