#pragma once
// A house built by hand for the house tests: a two-room floor plan, a catalog
// of four box-shaped items, and objects placed on purpose (a table in the
// middle of room 0 with a vase on it, a chair beside it, a picture on the
// room's north wall).
#include <random>
#include <string>
#include <vector>

#include "stegnav/scene/catalog.hpp"
#include "stegnav/scene/house_layout.hpp"
#include "stegnav/scene/shapes.hpp"

namespace stegnav::test {

// Indices of the hand-placed objects in hand_layout().objects.
constexpr int kTable = 0, kVase = 1, kChair = 2, kPicture = 3;

// Items "test#table" (1.2 x 0.75 x 0.8 m), "test#vase", "test#chair" and
// "test#picture", each a single box of its size in the item frame.
inline scene::FurnitureCatalog box_catalog() {
  struct Spec {
    const char* id;
    const char* category;
    const char* color;
    Vec3f size_m;
    Vec3f rgb;
  };
  const Spec specs[] = {
      {"table", "table", "brown", {1.2f, 0.75f, 0.8f}, {0.5f, 0.3f, 0.15f}},
      {"vase", "vase", "white", {0.2f, 0.3f, 0.2f}, {0.9f, 0.9f, 0.9f}},
      {"chair", "chair", "black", {0.5f, 0.9f, 0.5f}, {0.1f, 0.1f, 0.1f}},
      {"picture", "picture", "red", {0.6f, 0.4f, 0.04f}, {0.8f, 0.1f, 0.1f}},
  };
  std::vector<scene::CatalogItem> items;
  std::vector<TriangleMesh> models;
  for (const Spec& spec : specs) {
    scene::CatalogItem item;
    item.id = std::string("test#") + spec.id;
    item.name = std::string("Test ") + spec.id;
    item.category = spec.category;
    item.color_name = spec.color;
    item.source = "test";
    item.size_m = spec.size_m;
    items.push_back(item);
    TriangleMesh model;
    const std::uint32_t material = scene::append_material(&model, spec.id, spec.rgb);
    const Vec3f half(0.5f * spec.size_m.x(), 0.0f, 0.5f * spec.size_m.z());
    scene::append_box(&model, Vec3f(-half.x(), 0.0f, -half.z()), Vec3f(half.x(), spec.size_m.y(), half.z()), material);
    models.push_back(model);
  }
  return scene::FurnitureCatalog(std::move(items), std::move(models));
}

// Two rooms (make_floor_plan with seed 5), furnished by hand from `catalog`
// (box_catalog()): see the top of this file.
inline scene::HouseLayout hand_layout(const scene::FurnitureCatalog& catalog, float wall_thickness_m = 0.1f) {
  scene::FloorPlanConfig config;
  config.min_rooms = config.max_rooms = 2;
  std::mt19937_64 rng(5);
  scene::HouseLayout layout;
  layout.plan = scene::make_floor_plan(config, &rng);
  const scene::Room& room = layout.plan.rooms[0];
  const Vec2f c = room.rect.center();
  auto place = [&](const char* id, Vec3f base, float yaw, scene::Mount mount, int support) {
    scene::PlacedObject object;
    object.item = catalog.find(std::string("test#") + id);
    object.region_id = room.region_id;
    object.base_m = base;
    object.yaw_deg = yaw;
    object.mount = mount;
    object.support = support;
    object.against_wall = mount == scene::Mount::wall;
    layout.objects.push_back(object);
  };
  place("table", Vec3f(c.x(), 0.0f, c.y()), 0.0f, scene::Mount::floor, -1);
  place("vase", Vec3f(c.x() + 0.2f, 0.75f, c.y()), 0.0f, scene::Mount::surface, kTable);
  // 10 cm in front of the table's +z edge, facing it
  place("chair", Vec3f(c.x(), 0.0f, c.y() + 0.4f + 0.1f + 0.25f), 180.0f, scene::Mount::floor, -1);
  // on the north wall (z0), its back on the wall face, front into the room
  place("picture", Vec3f(c.x(), 1.3f, room.rect.z0 + 0.5f * wall_thickness_m + 0.02f), 0.0f, scene::Mount::wall, -1);
  return layout;
}

}  // namespace stegnav::test
