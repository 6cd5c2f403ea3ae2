// The pieces floor plans are made of: partitions, room types, doors.
#include "floor_plan_parts.hpp"

#include <algorithm>
#include <cmath>

#include "stegnav/core/error.hpp"

namespace stegnav::scene {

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

// Room types in the order rooms get them: a house of one storey, the ground
// floor and the upper floors of a house of several.
const std::vector<RoomType> kSingleStoreyOrder = {
    RoomType::living_room, RoomType::kitchen, RoomType::bedroom,      RoomType::bathroom,
    RoomType::dining_room, RoomType::bedroom, RoomType::office,       RoomType::bathroom,
    RoomType::hallway,     RoomType::bedroom, RoomType::laundry_room, RoomType::office};
const std::vector<RoomType> kGroundFloorOrder = {
    RoomType::living_room, RoomType::kitchen, RoomType::bathroom, RoomType::dining_room, RoomType::office,
    RoomType::laundry_room, RoomType::bedroom, RoomType::living_room, RoomType::bathroom};
const std::vector<RoomType> kUpperFloorOrder = {
    RoomType::bedroom, RoomType::bathroom, RoomType::bedroom, RoomType::office,  RoomType::bedroom,
    RoomType::bathroom, RoomType::living_room, RoomType::bedroom, RoomType::laundry_room};

static int size_rank(RoomType t) {
  switch (t) {
    case RoomType::living_room: return 0;
    case RoomType::dining_room: return 1;
    case RoomType::kitchen: return 2;
    case RoomType::bedroom: return 3;
    case RoomType::office: return 4;
    case RoomType::hallway: return 5;
    case RoomType::laundry_room: return 6;
    case RoomType::bathroom: return 7;
    case RoomType::stairs: return 8;
  }
  return 8;
}

// Room types by count from `order`, then matched to rooms by size: the
// living room gets the largest room, bathrooms the smallest. Rooms already
// typed as hallways keep their type.
void assign_types(std::vector<Room>* rooms, const std::vector<RoomType>& order) {
  std::vector<size_t> free;
  for (size_t i = 0; i < rooms->size(); ++i) {
    if ((*rooms)[i].type != RoomType::hallway) free.push_back(i);
  }
  std::vector<RoomType> types;
  for (size_t i = 0; i < free.size(); ++i) types.push_back(order[i % order.size()]);
  std::stable_sort(types.begin(), types.end(), [&](RoomType a, RoomType b) { return size_rank(a) < size_rank(b); });
  std::stable_sort(free.begin(), free.end(),
                   [&](size_t a, size_t b) { return (*rooms)[a].rect.area() > (*rooms)[b].rect.area(); });
  for (size_t k = 0; k < free.size(); ++k) (*rooms)[free[k]].type = types[k];
}

bool is_leaf_type(RoomType t) { return t == RoomType::bathroom || t == RoomType::laundry_room; }

static Door place_door(const SharedEdge& edge, float width, std::mt19937_64* rng) {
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


}  // namespace stegnav::scene
