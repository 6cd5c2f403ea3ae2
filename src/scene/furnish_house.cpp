// Furnishing storey by storey.
#include "stegnav/scene/furnish_house.hpp"

#include <vector>

namespace stegnav::scene {

FloorPlan storey_plan_of(const FloorPlan& plan, int storey) {
  if (plan.storeys < 2) return plan;
  FloorPlan out;
  out.footprint = plan.footprint;
  std::vector<int> local(plan.rooms.size(), -1);
  for (const Room& room : plan.rooms) {
    if (room.storey != storey) continue;
    local[room.region_id] = static_cast<int>(out.rooms.size());
    Room copy = room;
    copy.region_id = local[room.region_id];
    copy.storey = 0;
    out.rooms.push_back(copy);
  }
  // doors and walls of the storey, with the rooms on their sides renumbered
  auto keep = [&](const auto& items, auto* kept) {
    for (auto item : items) {
      if (item.storey != storey) continue;
      item.room_a = item.room_a < 0 ? item.room_a : local[item.room_a];
      item.room_b = item.room_b < 0 ? item.room_b : local[item.room_b];
      item.storey = 0;
      kept->push_back(item);
    }
  };
  keep(plan.doors, &out.doors);
  keep(plan.walls, &out.walls);
  return out;
}

HouseLayout furnish_house(const FloorPlan& plan, const FurnitureCatalog& catalog, const FurnishConfig& config,
                          std::mt19937_64* rng) {
  if (plan.storeys < 2) return furnish(plan, catalog, config, rng);
  HouseLayout layout;
  layout.plan = plan;
  for (int k = 0; k < plan.storeys; ++k) {
    std::vector<int> global;  // local region id -> the house's
    for (const Room& room : plan.rooms) {
      if (room.storey == k) global.push_back(room.region_id);
    }
    const HouseLayout storey = furnish(storey_plan_of(plan, k), catalog, config, rng);
    const int offset = static_cast<int>(layout.objects.size());
    const float y = plan.floor_y(k);
    for (PlacedObject object : storey.objects) {
      object.region_id = object.region_id < 0 ? -1 : global.at(object.region_id);
      object.base_m.y() += y;
      if (object.support >= 0) object.support += offset;
      layout.objects.push_back(object);
    }
    layout.dropped_items += storey.dropped_items;
    layout.primitive_fallbacks += storey.primitive_fallbacks;
    layout.retyped_rooms += storey.retyped_rooms;
    for (const Room& room : storey.plan.rooms) layout.plan.rooms.at(global.at(room.region_id)).type = room.type;
  }
  return layout;
}

}  // namespace stegnav::scene
