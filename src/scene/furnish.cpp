// Furnishing a floor plan room by room (see furnish_rules.cpp for what goes where).
#include <algorithm>
#include <cmath>

#include "furnish_room.hpp"
#include "stegnav/scene/house_layout.hpp"

namespace stegnav::scene {

namespace {

// Width along x and depth along z of an item turned by a multiple of 90 degrees.
Vec2f turned_size(const CatalogItem& item, float yaw_deg) {
  const int quarter = static_cast<int>(std::lround(yaw_deg / 90.0f)) & 1;
  return quarter ? Vec2f(item.size_m.z(), item.size_m.x()) : Vec2f(item.size_m.x(), item.size_m.z());
}

}  // namespace

Rect2 PlacedObject::footprint() const {
  const Vec2f half = 0.5f * turned_size(*item, yaw_deg);
  return {base_m.x() - half.x(), base_m.z() - half.y(), base_m.x() + half.x(), base_m.z() + half.y()};
}

Box3f PlacedObject::bounds_m() const {
  const Rect2 f = footprint();
  Box3f box;
  box.min_m = Vec3f(f.x0, base_m.y(), f.z0);
  box.max_m = Vec3f(f.x1, base_m.y() + item->size_m.y(), f.z1);
  return box;
}

int count_primitive_fallbacks(const HouseLayout& layout) {
  return static_cast<int>(std::count_if(layout.objects.begin(), layout.objects.end(), [](const PlacedObject& o) {
    return o.item != nullptr && o.item->primitive_fallback;
  }));
}

HouseLayout furnish(const FloorPlan& plan, const FurnitureCatalog& catalog, const FurnishConfig& config,
                    std::mt19937_64* rng) {
  HouseLayout layout;
  layout.plan = plan;
  for (const Room& room : plan.rooms) {
    RoomFurnisher furnisher(layout.plan, room, catalog, config, rng, &layout);
    if (furnisher.furnish()) continue;
    // a room too small for what defines its type (a bedroom without room for
    // a bed) is a hallway
    Room hallway = room;
    hallway.type = RoomType::hallway;
    layout.plan.rooms[room.region_id].type = RoomType::hallway;
    ++layout.retyped_rooms;
    RoomFurnisher(layout.plan, hallway, catalog, config, rng, &layout).furnish();
  }
  return layout;
}

}  // namespace stegnav::scene
