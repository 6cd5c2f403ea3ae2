// Floor plans by binary space partition of a rectangular footprint, with a
// spanning tree of doors (bathrooms as leaves) plus a few extra doors.
#include "stegnav/scene/floor_plan.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "floor_plan_walls.hpp"
#include "stegnav/core/error.hpp"

namespace stegnav::scene {
namespace {

float uniform(std::mt19937_64* rng, float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(*rng);
}

float snap(float v, float step) { return std::round(v / step) * step; }

// Splits rooms until there are `count` or none can be split any more.
std::vector<Rect2> partition(const Rect2& footprint, int count, float min_side, std::mt19937_64* rng) {
  std::vector<Rect2> rects = {footprint};
  while (static_cast<int>(rects.size()) < count) {
    // the largest rectangle that can still be split along its longer side
    int pick = -1;
    for (size_t i = 0; i < rects.size(); ++i) {
      const float longer = std::max(rects[i].width_x(), rects[i].depth_z());
      if (longer >= 2.0f * min_side && (pick < 0 || rects[i].area() > rects[pick].area())) pick = static_cast<int>(i);
    }
    if (pick < 0) break;
    const Rect2 r = rects[pick];
    const bool split_x = r.width_x() >= r.depth_z();
    const float lo = split_x ? r.x0 : r.z0, hi = split_x ? r.x1 : r.z1;
    const float t = uniform(rng, 0.35f, 0.65f);
    const float cut = std::clamp(snap(lo + t * (hi - lo), 0.05f), lo + min_side, hi - min_side);
    Rect2 a = r, b = r;
    if (split_x) {
      a.x1 = cut;
      b.x0 = cut;
    } else {
      a.z1 = cut;
      b.z0 = cut;
    }
    rects[pick] = a;
    rects.push_back(b);
  }
  return rects;
}

// Room types by count, then matched to rooms by size: the living room gets
// the largest room, bathrooms the smallest.
void assign_types(std::vector<Room>* rooms) {
  static const RoomType kOrder[] = {RoomType::living_room, RoomType::kitchen,     RoomType::bedroom,
                                    RoomType::bathroom,    RoomType::dining_room, RoomType::bedroom,
                                    RoomType::office,      RoomType::bathroom,    RoomType::hallway,
                                    RoomType::bedroom,     RoomType::laundry_room, RoomType::office};
  auto size_rank = [](RoomType t) {
    switch (t) {
      case RoomType::living_room: return 0;
      case RoomType::dining_room: return 1;
      case RoomType::kitchen: return 2;
      case RoomType::bedroom: return 3;
      case RoomType::office: return 4;
      case RoomType::hallway: return 5;
      case RoomType::laundry_room: return 6;
      case RoomType::bathroom: return 7;
    }
    return 8;
  };
  std::vector<RoomType> types;
  for (size_t i = 0; i < rooms->size(); ++i) types.push_back(kOrder[i % std::size(kOrder)]);
  std::stable_sort(types.begin(), types.end(), [&](RoomType a, RoomType b) { return size_rank(a) < size_rank(b); });
  std::vector<size_t> by_area(rooms->size());
  for (size_t i = 0; i < by_area.size(); ++i) by_area[i] = i;
  std::stable_sort(by_area.begin(), by_area.end(),
                   [&](size_t a, size_t b) { return (*rooms)[a].rect.area() > (*rooms)[b].rect.area(); });
  for (size_t k = 0; k < by_area.size(); ++k) (*rooms)[by_area[k]].type = types[k];
}

bool is_leaf_type(RoomType t) { return t == RoomType::bathroom || t == RoomType::laundry_room; }

Door place_door(const SharedEdge& edge, float width, std::mt19937_64* rng) {
  Door door;
  door.room_a = edge.room_a;
  door.room_b = edge.room_b;
  door.width_m = width;
  door.along_x = edge.along_x;
  const float margin = 0.3f + 0.5f * width;
  const float along = edge.to - edge.from > 2.0f * margin ? snap(uniform(rng, edge.from + margin, edge.to - margin), 0.05f)
                                                           : 0.5f * (edge.from + edge.to);
  door.center_xz = edge.along_x ? Vec2f(along, edge.line) : Vec2f(edge.line, along);
  return door;
}

// A random spanning tree over the shared edges from the living room, never
// passing through a bathroom, then extra doors between non-bathroom rooms.
std::vector<Door> make_doors(const std::vector<Room>& rooms, const std::vector<SharedEdge>& edges,
                             const FloorPlanConfig& config, std::mt19937_64* rng) {
  std::vector<Door> doors;
  std::vector<bool> reached(rooms.size(), false);
  std::vector<bool> used(edges.size(), false);
  reached[0] = true;  // rooms[0] is the living room (see make_floor_plan)
  for (size_t linked = 1; linked < rooms.size(); ++linked) {
    std::vector<size_t> frontier, fallback;
    for (size_t e = 0; e < edges.size(); ++e) {
      const bool a = reached[edges[e].room_a], b = reached[edges[e].room_b];
      if (a == b) continue;
      const int parent = a ? edges[e].room_a : edges[e].room_b;
      (is_leaf_type(rooms[parent].type) ? fallback : frontier).push_back(e);
    }
    const std::vector<size_t>& choices = frontier.empty() ? fallback : frontier;
    if (choices.empty()) throw Error("floor plan: rooms cannot all be connected (no shared wall wide enough)");
    const size_t e = choices[std::uniform_int_distribution<size_t>(0, choices.size() - 1)(*rng)];
    used[e] = true;
    reached[edges[e].room_a] = reached[edges[e].room_b] = true;
    doors.push_back(place_door(edges[e], config.door_width_m, rng));
  }
  for (size_t e = 0; e < edges.size(); ++e) {
    if (used[e] || is_leaf_type(rooms[edges[e].room_a].type) || is_leaf_type(rooms[edges[e].room_b].type)) continue;
    if (uniform(rng, 0.0f, 1.0f) < config.extra_door_chance) doors.push_back(place_door(edges[e], config.door_width_m, rng));
  }
  return doors;
}

}  // namespace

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
  assign_types(&plan.rooms);
  // the living room first, so that region ids read naturally and doors grow from it
  std::stable_partition(plan.rooms.begin(), plan.rooms.end(),
                        [](const Room& r) { return r.type == RoomType::living_room; });
  for (size_t i = 0; i < plan.rooms.size(); ++i) plan.rooms[i].region_id = static_cast<int>(i);

  const auto edges = shared_edges(plan.rooms, config.door_width_m + 0.6f);
  plan.doors = make_doors(plan.rooms, edges, config, rng);
  plan.walls = wall_segments(plan);
  return plan;
}

int room_at(const FloorPlan& plan, const Vec2f& p_xz) {
  for (const Room& room : plan.rooms) {
    if (room.rect.contains(p_xz)) return room.region_id;
  }
  return -1;
}

}  // namespace stegnav::scene
