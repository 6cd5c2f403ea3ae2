// What a generated scene holds, with the relations between its objects.
#include "stegnav/scene/scene_info.hpp"

#include <algorithm>
#include <cmath>

#include "stegnav/core/error.hpp"
#include "stegnav/scene/color_names.hpp"

namespace stegnav::scene {
namespace {

std::string to_string(Mount mount) {
  switch (mount) {
    case Mount::floor: return "floor";
    case Mount::surface: return "surface";
    case Mount::wall: return "wall";
  }
  return "floor";
}

// Gap (in metres) between two boxes seen from above; 0 when they overlap.
float horizontal_gap_m(const Box3f& a, const Box3f& b) {
  const float dx = std::max({0.0f, a.min_m.x() - b.max_m.x(), b.min_m.x() - a.max_m.x()});
  const float dz = std::max({0.0f, a.min_m.z() - b.max_m.z(), b.min_m.z() - a.max_m.z()});
  return std::hypot(dx, dz);
}

// Gap (in metres) between two boxes in 3D; 0 when they touch or overlap.
float gap_m(const Box3f& a, const Box3f& b) {
  const Vec3f d = (a.min_m - b.max_m).cwiseMax(b.min_m - a.max_m).cwiseMax(Vec3f::Zero());
  return d.norm();
}

RoomInfo room_info(const FloorPlan& plan, const Room& room, const HouseMesh& house) {
  RoomInfo info;
  info.storey = room.storey;
  info.floor_y_m = plan.floor_y(room.storey);
  info.region_id = room.region_id;
  info.type = to_string(room.type);
  const Rect2& r = room.rect;
  // counter-clockwise seen from above (from +y, x to the right, z down the page)
  info.polygon_xz = {Vec2f(r.x0, r.z0), Vec2f(r.x0, r.z1), Vec2f(r.x1, r.z1), Vec2f(r.x1, r.z0)};
  info.area_m2 = r.area();
  info.floor_id = house.room_floor_instance.at(room.region_id);
  info.ceiling_id = house.room_ceiling_instance.at(room.region_id);
  return info;
}

// What object i rests on: its support, its room's floor, or the nearest wall.
ObjectRef resting_on(const HouseLayout& layout, const HouseMesh& house, const std::vector<StructureBox>& structure,
                     const std::vector<Box3f>& bounds, size_t i) {
  const PlacedObject& object = layout.objects[i];
  if (object.mount == Mount::surface && object.support >= 0) {
    const PlacedObject& support = layout.objects.at(object.support);
    return {house.object_instance[object.support], support.item->category};
  }
  if (object.mount == Mount::wall) {
    const Box3f& box = bounds[house.object_instance[i]];
    size_t best = 0;
    for (size_t k = 1; k < structure.size(); ++k) {
      if (gap_m(box, structure[k].box_m) < gap_m(box, structure[best].box_m)) best = k;
    }
    if (!structure.empty()) return {house.structure_instance[best], "wall"};
  }
  int region = object.region_id;
  if (region < 0) {
    region = room_at(layout.plan, Vec2f(object.base_m.x(), object.base_m.z()), layout.plan.storey_at(object.base_m.y()));
  }
  if (region < 0) return {0, "floor"};
  return {house.room_floor_instance.at(region), "floor"};
}

// Up to kMaxNeighbours objects of the same room within kNextToGap_m, nearest first.
std::vector<ObjectRef> neighbours(const HouseLayout& layout, const HouseMesh& house, const std::vector<Box3f>& bounds,
                                  size_t i) {
  const PlacedObject& object = layout.objects[i];
  std::vector<std::pair<float, size_t>> near;
  for (size_t j = 0; j < layout.objects.size(); ++j) {
    const PlacedObject& other = layout.objects[j];
    if (j == i || other.region_id != object.region_id) continue;
    if (object.support == static_cast<int>(j) || other.support == static_cast<int>(i)) continue;
    const float gap = horizontal_gap_m(bounds[house.object_instance[i]], bounds[house.object_instance[j]]);
    if (gap <= kNextToGap_m) near.emplace_back(gap, j);
  }
  // objects are in id order, so ties fall to the lower id
  std::stable_sort(near.begin(), near.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<ObjectRef> out;
  for (size_t k = 0; k < near.size() && k < kMaxNeighbours; ++k) {
    const size_t j = near[k].second;
    out.push_back({house.object_instance[j], layout.objects[j].item->category});
  }
  return out;
}

}  // namespace

const ObjectInfo* SceneInfo::find(std::uint32_t id) const {
  for (const ObjectInfo& object : objects) {
    if (object.id == id) return &object;
  }
  return nullptr;
}

SceneInfo make_scene_info(const std::string& scene_name, const HouseLayout& layout, const HouseMesh& house,
                          const FurnitureCatalog& catalog, const HouseMeshConfig& config) {
  STEGNAV_CHECK(house.object_instance.size() == layout.objects.size(), "house mesh built from this layout");
  SceneInfo info;
  info.scene = scene_name;
  info.wall_height_m = config.wall_height_m;
  info.storeys = layout.plan.storeys;
  info.storey_height_m = layout.plan.storey_height_m;
  for (const Room& room : layout.plan.rooms) info.rooms.push_back(room_info(layout.plan, room, house));
  for (const Door& door : layout.plan.doors) {
    info.doors.push_back(DoorInfo{door.room_a, door.room_b, door.center_xz, door.along_x, door.width_m, door.storey});
  }
  const std::vector<StructureBox> structure = structure_boxes(layout.plan, config);
  const std::vector<Box3f> bounds = instance_bounds(house);
  for (size_t i = 0; i < layout.objects.size(); ++i) {
    const PlacedObject& placed = layout.objects[i];
    const CatalogItem& item = *placed.item;
    ObjectInfo object;
    object.id = house.object_instance[i];
    object.category = item.category;
    object.source = item.source;
    object.item_id = item.id;
    object.item_name = item.name;
    object.bounds_m = bounds[object.id];
    object.region_id = placed.region_id;
    if (placed.region_id >= 0) object.room_type = to_string(layout.plan.rooms.at(placed.region_id).type);
    object.color = item.color_name.empty() ? dominant_color_name(catalog.model(item)) : item.color_name;
    object.mount = to_string(placed.mount);
    object.yaw_deg = placed.yaw_deg;
    object.on = resting_on(layout, house, structure, bounds, i);
    object.next_to = neighbours(layout, house, bounds, i);
    info.objects.push_back(std::move(object));
  }
  return info;
}

}  // namespace stegnav::scene
