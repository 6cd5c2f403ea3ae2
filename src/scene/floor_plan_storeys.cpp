// Houses of several storeys: one footprint, a stairwell at the same place on
// every storey (entered from a hallway below it), and each storey's other
// rooms partitioned anew.
#include <algorithm>
#include <cmath>

#include "floor_plan_parts.hpp"
#include "floor_plan_walls.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/scene/floor_plan.hpp"
#include "stegnav/scene/stairs.hpp"

namespace stegnav::scene {
namespace {

// Where the stairwell stands: a strip of kStairwellWidth_m along the
// footprint's x0 side holds, from z = 0, the hallway, the stairwell and,
// when room is left, one more room.
struct StripLayout {
  Rect2 hallway, stairwell, beyond;  // beyond is empty (zero area) when the stairwell reaches z1
  Rect2 rest;                        // the footprint's other part, x from the strip to x1
};

StripLayout strip_layout(const Rect2& footprint, float stair_depth_m, float min_side_m, std::mt19937_64* rng) {
  const float x1 = footprint.x0 + kStairwellWidth_m;
  const float room_left = footprint.depth_z() - stair_depth_m;  // for the hallway and the room beyond
  // the hallway is min_side..; what is left beyond is either nothing or a room of min_side or more
  float hallway = min_side_m;
  if (room_left >= 2.0f * min_side_m) {
    hallway = snap(uniform(rng, min_side_m, room_left - min_side_m), 0.05f);
    if (uniform(rng, 0.0f, 1.0f) < 0.3f) hallway = room_left;  // the stairwell at the far end
  } else {
    hallway = room_left;
  }
  StripLayout out;
  const float s0 = footprint.z0 + hallway, s1 = s0 + stair_depth_m;
  out.hallway = {footprint.x0, footprint.z0, x1, s0};
  out.stairwell = {footprint.x0, s0, x1, s1};
  out.beyond = {footprint.x0, s1, x1, footprint.z1};
  out.rest = {x1, footprint.z0, footprint.x1, footprint.z1};
  return out;
}

// One storey's rooms, doors and walls, region ids from 0; the stair room last.
FloorPlan storey_plan(const FloorPlanConfig& config, const Rect2& footprint, const StripLayout& strip, int rooms,
                      int storey, std::mt19937_64* rng) {
  FloorPlan plan;
  plan.footprint = footprint;
  const bool beyond = strip.beyond.depth_z() > 1e-3f;
  auto add = [&](const Rect2& rect, RoomType type) {
    plan.rooms.push_back(Room{static_cast<int>(plan.rooms.size()), type, rect, storey});
  };
  add(strip.hallway, RoomType::hallway);
  if (beyond) add(strip.beyond, RoomType::living_room);  // untyped until assign_types
  const int others = std::max(1, rooms - static_cast<int>(plan.rooms.size()));
  for (const Rect2& rect : partition(strip.rest, others, config.min_room_side_m, rng)) add(rect, RoomType::living_room);
  assign_types(&plan.rooms, storey == 0 ? kGroundFloorOrder : kUpperFloorOrder);
  if (storey == 0) {
    // the living room first, so doors grow from it (the hallway stays reachable)
    std::stable_partition(plan.rooms.begin(), plan.rooms.end(),
                          [](const Room& r) { return r.type == RoomType::living_room; });
  }
  for (size_t i = 0; i < plan.rooms.size(); ++i) plan.rooms[i].region_id = static_cast<int>(i);
  const auto edges = shared_edges(plan.rooms, config.door_width_m + 0.6f);
  plan.doors = make_doors(plan.rooms, edges, config, rng);
  int hallway = -1;
  for (const Room& room : plan.rooms) {
    if (room.rect.x0 == strip.hallway.x0 && room.rect.z0 == strip.hallway.z0 && room.rect.x1 == strip.hallway.x1 &&
        room.rect.z1 == strip.hallway.z1) {
      hallway = room.region_id;
    }
  }
  STEGNAV_CHECK(hallway >= 0, "the storey has its hallway");
  const int stair_room = static_cast<int>(plan.rooms.size());
  add(strip.stairwell, RoomType::stairs);
  Door door;
  door.room_a = hallway;
  door.room_b = stair_room;
  door.along_x = true;  // in the hallway's z1 wall
  door.center_xz = Vec2f(strip.stairwell.center().x(), strip.stairwell.z0);
  door.width_m = config.door_width_m;
  door.storey = storey;
  plan.doors.push_back(door);
  for (Door& d : plan.doors) d.storey = storey;
  plan.walls = wall_segments(plan);
  return plan;
}

// Appends a storey's plan to the house's, renumbering its regions.
void append_storey(const FloorPlan& storey, FloorPlan* house) {
  const int offset = static_cast<int>(house->rooms.size());
  auto shift = [&](int room) { return room < 0 ? room : room + offset; };
  for (Room room : storey.rooms) {
    room.region_id += offset;
    if (room.type == RoomType::stairs) house->stair_rooms.push_back(room.region_id);
    house->rooms.push_back(room);
  }
  for (Door door : storey.doors) {
    door.room_a = shift(door.room_a);
    door.room_b = shift(door.room_b);
    house->doors.push_back(door);
  }
  for (WallSegment wall : storey.walls) {
    wall.room_a = shift(wall.room_a);
    wall.room_b = shift(wall.room_b);
    house->walls.push_back(wall);
  }
}

}  // namespace

int draw_storeys(const FloorPlanConfig& config, std::mt19937_64* rng) {
  config.validate();
  std::discrete_distribution<int> pick(config.storey_weights.begin(), config.storey_weights.end());
  return pick(*rng) + 1;
}

FloorPlan make_house_plan(const FloorPlanConfig& config, int storeys, float storey_height_m, std::mt19937_64* rng) {
  config.validate();
  if (storeys < 1 || storeys > 3) throw Error(cat("floor plan: storeys = ", storeys, ": must be 1, 2 or 3"));
  if (storeys == 1) return make_floor_plan(config, rng);
  if (!(storey_height_m >= 2.0f && storey_height_m <= 6.0f)) {
    throw Error(cat("floor plan: storey height ", storey_height_m, " m: must be in [2, 6]"));
  }
  const int count = std::uniform_int_distribution<int>(config.min_rooms, config.max_rooms)(*rng);
  std::vector<int> per_storey(storeys, count / storeys);
  for (int k = 0; k < count % storeys; ++k) ++per_storey[k];
  for (int& n : per_storey) n = std::max(n, 2);

  const float stair_depth = stairwell_depth_m(storey_height_m);
  const float min_side = config.min_room_side_m;
  const float area = std::clamp(per_storey[0] * uniform(rng, 11.0f, 19.0f) + kStairwellWidth_m * stair_depth,
                                config.min_area_m2, config.max_area_m2);
  const float aspect = uniform(rng, 1.0f, 1.6f);
  // the longer side along z, deep enough for the hallway and the stairwell
  const float depth = std::max(snap(std::sqrt(area * aspect), 0.1f), snap(stair_depth + min_side + 0.05f, 0.1f));
  const float width = std::max(snap(area / depth, 0.1f), snap(kStairwellWidth_m + min_side + 0.05f, 0.1f));

  FloorPlan house;
  house.footprint = {0.0f, 0.0f, width, depth};
  house.storeys = storeys;
  house.storey_height_m = storey_height_m;
  const StripLayout strip = strip_layout(house.footprint, stair_depth, min_side, rng);
  house.stairwell = strip.stairwell;
  for (int k = 0; k < storeys; ++k) append_storey(storey_plan(config, house.footprint, strip, per_storey[k], k, rng), &house);
  return house;
}

}  // namespace stegnav::scene
