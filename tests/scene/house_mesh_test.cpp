// The furnished house as one mesh (stegnav/scene/house_mesh.hpp).
#include "stegnav/scene/house_mesh.hpp"

#include <catch2/catch.hpp>

#include <set>

#include "scene/house_fixtures.hpp"
#include "support/mesh_builders.hpp"

namespace stegnav::test {
namespace {

Vec3f normal(const TriangleMesh& mesh, size_t t) {
  return (triangle_corner(mesh, t, 1) - triangle_corner(mesh, t, 0)).cross(triangle_corner(mesh, t, 2) - triangle_corner(mesh, t, 0)).normalized();
}

bool inside_any(const std::vector<scene::StructureBox>& boxes, const Vec3f& p) {
  for (const scene::StructureBox& b : boxes) {
    if ((p.array() > b.box_m.min_m.array()).all() && (p.array() < b.box_m.max_m.array()).all()) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("house mesh: instances in order, each with its category and room", "[house]") {
  const scene::FurnitureCatalog catalog = box_catalog();
  const scene::HouseLayout layout = hand_layout(catalog);
  const scene::HouseMesh house = scene::build_house_mesh(layout, catalog, scene::HouseMeshConfig{});
  const auto& plan = layout.plan;
  const size_t structure = plan.walls.size() + plan.doors.size();
  const auto& objects = house.semantics.objects();
  REQUIRE(objects.size() == 2 * plan.rooms.size() + structure + layout.objects.size());
  for (size_t r = 0; r < plan.rooms.size(); ++r) {
    CHECK(house.room_floor_instance[r] == 2 * r + 1);
    CHECK(house.room_ceiling_instance[r] == 2 * r + 2);
    CHECK(house.semantics.find(2 * r + 1)->category == "floor");
    CHECK(house.semantics.find(2 * r + 2)->category == "ceiling");
    CHECK(house.semantics.find(2 * r + 1)->region_id == static_cast<int>(r));
  }
  REQUIRE(house.structure_instance.size() == structure);
  for (std::uint32_t id : house.structure_instance) CHECK(house.semantics.find(id)->category == "wall");
  REQUIRE(house.object_instance.size() == layout.objects.size());
  for (size_t i = 0; i < layout.objects.size(); ++i) {
    const sim::SemanticObject* object = house.semantics.find(house.object_instance[i]);
    CHECK(object->id == 2 * plan.rooms.size() + structure + i + 1);
    CHECK(object->category == layout.objects[i].item->category);
    CHECK(object->region_id == layout.objects[i].region_id);
  }
  // every triangle belongs to an annotated instance; colours distinct and not black
  REQUIRE(house.triangle_instance.size() == house.mesh.triangle_count());
  for (std::uint32_t id : house.triangle_instance) CHECK(house.semantics.find(id) != nullptr);
  std::set<std::uint32_t> colours;
  for (const sim::SemanticObject& o : objects) {
    CHECK(o.color_rgb != 0);
    CHECK(o.color_rgb == scene::instance_color(o.id));
    colours.insert(o.color_rgb);
  }
  CHECK(colours.size() == objects.size());
  house.mesh.validate("house");
}

TEST_CASE("house mesh: floors face up at y = 0, ceilings face down at the wall height", "[house]") {
  const scene::FurnitureCatalog catalog = box_catalog();
  const scene::HouseLayout layout = hand_layout(catalog);
  scene::HouseMeshConfig config;
  config.wall_height_m = 2.7f;
  const scene::HouseMesh house = scene::build_house_mesh(layout, catalog, config);
  std::set<std::uint32_t> floors(house.room_floor_instance.begin(), house.room_floor_instance.end());
  std::set<std::uint32_t> ceilings(house.room_ceiling_instance.begin(), house.room_ceiling_instance.end());
  size_t floor_tops = 0, ceiling_triangles = 0;
  for (size_t t = 0; t < house.mesh.triangle_count(); ++t) {
    const std::uint32_t id = house.triangle_instance[t];
    const Vec3f n = normal(house.mesh, t);
    if (ceilings.count(id)) {
      ++ceiling_triangles;
      CHECK(n.y() == Approx(-1.0f));
      CHECK(triangle_corner(house.mesh, t, 0).y() == Approx(2.7f));
    }
    if (floors.count(id) && n.y() > 0.5f) {
      ++floor_tops;
      CHECK(triangle_corner(house.mesh, t, 0).y() == Approx(0.0f).margin(1e-6));
    }
  }
  CHECK(ceiling_triangles == 2 * layout.plan.rooms.size());  // one quad each
  CHECK(floor_tops == 2 * layout.plan.rooms.size());
}

TEST_CASE("house mesh: walls close the corners and leave the doors open under a lintel", "[house]") {
  const scene::FurnitureCatalog catalog = box_catalog();
  const scene::HouseLayout layout = hand_layout(catalog);
  const scene::HouseMeshConfig config;
  const auto boxes = scene::structure_boxes(layout.plan, config);
  REQUIRE(boxes.size() == layout.plan.walls.size() + layout.plan.doors.size());
  for (const scene::Room& room : layout.plan.rooms) {
    const scene::Rect2& r = room.rect;
    for (const Vec2f& c : std::vector<Vec2f>{{r.x0, r.z0}, {r.x1, r.z0}, {r.x0, r.z1}, {r.x1, r.z1}}) {
      // the corner's whole square of wall, outer corners included (1 mm inset)
      for (float dx : {-0.045f, 0.0f, 0.045f}) {
        for (float dz : {-0.045f, 0.0f, 0.045f}) CHECK(inside_any(boxes, Vec3f(c.x() + dx, 1.0f, c.y() + dz)));
      }
    }
  }
  for (const scene::Door& door : layout.plan.doors) {
    const Vec2f c = door.center_xz;
    const Vec2f edge = door.along_x ? Vec2f(0.5f * door.width_m - 0.01f, 0.0f) : Vec2f(0.0f, 0.5f * door.width_m - 0.01f);
    for (const Vec2f& p : std::vector<Vec2f>{c, c + edge, c - edge}) {
      CHECK_FALSE(inside_any(boxes, Vec3f(p.x(), 1.0f, p.y())));
      CHECK_FALSE(inside_any(boxes, Vec3f(p.x(), 2.05f, p.y())));
      CHECK(inside_any(boxes, Vec3f(p.x(), 2.3f, p.y())));
    }
  }
}

TEST_CASE("house mesh: models turned by yaw and set on their base", "[house]") {
  const scene::FurnitureCatalog catalog = box_catalog();
  scene::HouseLayout layout = hand_layout(catalog);
  layout.objects[kTable].yaw_deg = 90.0f;  // 1.2 m along x becomes 1.2 m along z
  const scene::HouseMesh house = scene::build_house_mesh(layout, catalog, scene::HouseMeshConfig{});
  const std::vector<Box3f> bounds = scene::instance_bounds(house);
  for (size_t i = 0; i < layout.objects.size(); ++i) {
    const Box3f want = layout.objects[i].bounds_m();
    const Box3f got = bounds[house.object_instance[i]];
    INFO("object " << i);
    CHECK((got.min_m - want.min_m).norm() < 1e-5f);
    CHECK((got.max_m - want.max_m).norm() < 1e-5f);
  }
  CHECK(bounds[house.object_instance[kTable]].size_m().z() == Approx(1.2f));
}

TEST_CASE("house mesh: a model's materials are added once however often it is placed", "[house]") {
  const scene::FurnitureCatalog catalog = box_catalog();
  scene::HouseLayout layout = hand_layout(catalog);
  const size_t one = scene::build_house_mesh(layout, catalog, {}).mesh.materials.size();
  scene::PlacedObject second = layout.objects[kChair];
  second.base_m.x() += 0.6f;
  layout.objects.push_back(second);
  const scene::HouseMesh house = scene::build_house_mesh(layout, catalog, {});
  CHECK(house.mesh.materials.size() == one);
  CHECK(house.object_instance.size() == 5);
}

TEST_CASE("house mesh: floor and wall paints vary with the material seed, deterministically", "[house]") {
  const scene::FurnitureCatalog catalog = box_catalog();
  const scene::HouseLayout layout = hand_layout(catalog);
  auto paint_names = [&](std::uint64_t seed) {
    scene::HouseMeshConfig config;
    config.material_seed = seed;
    std::vector<std::string> names;
    for (const Material& m : scene::build_house_mesh(layout, catalog, config).mesh.materials) names.push_back(m.name);
    return names;
  };
  CHECK(paint_names(3) == paint_names(3));
  std::set<std::vector<std::string>> variants;
  for (std::uint64_t seed = 0; seed < 8; ++seed) variants.insert(paint_names(seed));
  CHECK(variants.size() > 1);
  for (const std::string& name : paint_names(0)) {
    const bool known = name.rfind("floor ", 0) == 0 || name.rfind("wall ", 0) == 0 || name.rfind("ceiling", 0) == 0 ||
                       name == "table" || name == "vase" || name == "chair" || name == "picture";
    CHECK(known);
  }
}

TEST_CASE("house mesh: bad configs and objects without items are errors", "[house]") {
  const scene::FurnitureCatalog catalog = box_catalog();
  scene::HouseLayout layout = hand_layout(catalog);
  scene::HouseMeshConfig config;
  config.wall_height_m = 2.0f;
  CHECK_THROWS_WITH(scene::build_house_mesh(layout, catalog, config),
                    "house mesh: wall_height_m = 2: must be in (door_height_m = 2.1, 10]");
  layout.objects[kVase].item = nullptr;
  CHECK_THROWS_WITH(scene::build_house_mesh(layout, catalog, {}), "house mesh: object 1 has no catalog item");
}

}  // namespace stegnav::test
