// Single-storey floor plans (the parts are in floor_plan_parts.cpp, houses
// of several storeys in floor_plan_storeys.cpp).
#include "stegnav/scene/floor_plan.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "floor_plan_parts.hpp"
#include "floor_plan_walls.hpp"
#include "stegnav/core/error.hpp"

namespace stegnav::scene {

std::string to_string(RoomType type) {
  switch (type) {
    case RoomType::living_room: return "living room";
    case RoomType::kitchen: return "kitchen";
    case RoomType::bedroom: return "bedroom";
    case RoomType::bathroom: return "bathroom";
    case RoomType::dining_room: return "dining room";
    case RoomType::office: return "office";
    case RoomType::hallway: return "hallway";
    case RoomType::laundry_room: return "laundry room";
    case RoomType::stairs: return "stairs";
  }
  return "room";
}

void FloorPlanConfig::validate() const {
  if (min_rooms < 1 || max_rooms < min_rooms || max_rooms > 32) {
    throw Error(cat("floor plan: rooms = [", min_rooms, ", ", max_rooms, "]: must satisfy 1 <= min <= max <= 32"));
  }
  if (!(min_area_m2 > 0 && max_area_m2 >= min_area_m2)) {
    throw Error(cat("floor plan: area = [", min_area_m2, ", ", max_area_m2, "]: must satisfy 0 < min <= max"));
  }
  if (door_width_m < 0.9f) throw Error(cat("floor plan: door_width_m = ", door_width_m, ": must be >= 0.9"));
  if (storey_weights.empty() || storey_weights.size() > 3) {
    throw Error(cat("floor plan: storey_weights has ", storey_weights.size(), " entries: must have 1 to 3"));
  }
  float weight_sum = 0.0f;
  for (float w : storey_weights) {
    if (!(w >= 0.0f)) throw Error(cat("floor plan: storey_weights has ", w, ": weights must be >= 0"));
    weight_sum += w;
  }
  if (!(weight_sum > 0.0f)) throw Error("floor plan: storey_weights are all 0");
  if (min_room_side_m < door_width_m + 0.6f) {
    throw Error(cat("floor plan: min_room_side_m = ", min_room_side_m, ": must be >= door width + 0.6"));
  }
}

FloorPlan make_floor_plan(const FloorPlanConfig& config, std::mt19937_64* rng) {
  config.validate();
  const int count = std::uniform_int_distribution<int>(config.min_rooms, config.max_rooms)(*rng);
  const float area = std::clamp(count * uniform(rng, 11.0f, 19.0f), config.min_area_m2, config.max_area_m2);
  const float aspect = uniform(rng, 1.0f, 1.6f);
  const float width = snap(std::sqrt(area * aspect), 0.1f);
  const float depth = snap(area / width, 0.1f);

  FloorPlan plan;
  plan.footprint = {0.0f, 0.0f, width, depth};
  // minimum side shrinks for many rooms in a small house, never below the door's needs
  for (const Rect2& rect : partition(plan.footprint, count, config.min_room_side_m, rng)) {
    plan.rooms.push_back(Room{static_cast<int>(plan.rooms.size()), RoomType::living_room, rect});
  }
  for (Room& room : plan.rooms) room.type = RoomType::living_room;  // untyped
  assign_types(&plan.rooms, kSingleStoreyOrder);
  // the living room first, so that region ids read naturally and doors grow from it
  std::stable_partition(plan.rooms.begin(), plan.rooms.end(),
                        [](const Room& r) { return r.type == RoomType::living_room; });
  for (size_t i = 0; i < plan.rooms.size(); ++i) plan.rooms[i].region_id = static_cast<int>(i);

  const auto edges = shared_edges(plan.rooms, config.door_width_m + 0.6f);
  plan.doors = make_doors(plan.rooms, edges, config, rng);
  plan.walls = wall_segments(plan);
  return plan;
}

int room_at(const FloorPlan& plan, const Vec2f& p_xz, int storey) {
  for (const Room& room : plan.rooms) {
    if (room.storey == storey && room.rect.contains(p_xz)) return room.region_id;
  }
  return -1;
}

int FloorPlan::storey_at(float y) const {
  if (storeys < 2 || !(storey_height_m > 0.0f)) return 0;
  return std::clamp(static_cast<int>(std::lround(y / storey_height_m)), 0, storeys - 1);
}

}  // namespace stegnav::scene
