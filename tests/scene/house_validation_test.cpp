// Checking built houses with the simulator (stegnav/scene/house_validation.hpp).
#include "stegnav/scene/house_validation.hpp"

#include <catch2/catch.hpp>

#include "scene/house_fixtures.hpp"
#include "stegnav/core/error.hpp"

namespace stegnav::test {
namespace {

scene::HouseValidation check(const scene::HouseLayout& layout, const scene::FurnitureCatalog& catalog) {
  const scene::HouseMeshConfig config;
  const scene::HouseMesh house = scene::build_house_mesh(layout, catalog, config);
  return scene::validate_house("hand", layout, house, config);
}

// The problems of one kind.
std::vector<scene::HouseProblem> of(const scene::HouseValidation& v, scene::HouseCheck check) {
  std::vector<scene::HouseProblem> out;
  for (const auto& p : v.problems) {
    if (p.check == check) out.push_back(p);
  }
  return out;
}

std::string all_problems(const scene::HouseValidation& v) {
  std::string text;
  for (const auto& p : v.problems) text += p.detail + "\n";
  return text;
}

}  // namespace

TEST_CASE("house validation: the hand-made house passes, with view points near each object", "[house]") {
  const scene::FurnitureCatalog catalog = box_catalog();
  const scene::HouseLayout layout = hand_layout(catalog);
  const scene::HouseValidation v = check(layout, catalog);
  INFO(all_problems(v));
  CHECK(v.ok());
  REQUIRE(v.navmesh != nullptr);
  CHECK(v.largest_island_m2 > 2.5);
  sim::NavMeshQuery query(v.navmesh);
  REQUIRE(v.view_points_m.size() == layout.objects.size());
  for (size_t i = 0; i < layout.objects.size(); ++i) {
    INFO("object " << i);
    REQUIRE_FALSE(v.view_points_m[i].empty());
    const scene::Rect2 f = layout.objects[i].footprint();
    for (const Vec3f& p : v.view_points_m[i]) {
      CHECK(query.is_navigable(p));
      CHECK(query.island_of(p) == 0);
      const float dx = std::max({0.0f, f.x0 - p.x(), p.x() - f.x1}), dz = std::max({0.0f, f.z0 - p.z(), p.z() - f.z1});
      CHECK(std::hypot(dx, dz) <= 1.0f + 1e-4f);
    }
  }
}

TEST_CASE("house validation: an object moved into a wall is caught", "[house]") {
  const scene::FurnitureCatalog catalog = box_catalog();
  scene::HouseLayout layout = hand_layout(catalog);
  // the chair's centre onto room 0's west wall line
  layout.objects[kChair].base_m.x() = layout.plan.rooms[0].rect.x0;
  const scene::HouseValidation v = check(layout, catalog);
  const auto hits = of(v, scene::HouseCheck::object_hits_wall);
  REQUIRE(hits.size() >= 1);
  CHECK(hits[0].object == kChair);
  CHECK(hits[0].room == 0);
  CHECK(hits[0].detail.find("object 2 (chair, id ") == 0);
  CHECK(hits[0].detail.find(": intersects wall ") != std::string::npos);
  CHECK(of(v, scene::HouseCheck::object_hits_object).empty());
}

TEST_CASE("house validation: overlapping objects are caught, standing on a support is not", "[house]") {
  const scene::FurnitureCatalog catalog = box_catalog();
  scene::HouseLayout layout = hand_layout(catalog);
  CHECK(of(check(layout, catalog), scene::HouseCheck::object_hits_object).empty());  // the vase on the table
  layout.objects[kChair].base_m.z() -= 0.4f;  // into the table
  const auto hits = of(check(layout, catalog), scene::HouseCheck::object_hits_object);
  REQUIRE(hits.size() == 1);
  CHECK(hits[0].object == kTable);
  CHECK(hits[0].other == kChair);
}

TEST_CASE("house validation: an object no navigable point sees is caught", "[house]") {
  const scene::FurnitureCatalog catalog = box_catalog();
  scene::HouseLayout layout = hand_layout(catalog);
  // the picture on the outside of the house's north wall, facing away
  layout.objects[kPicture].base_m.z() = layout.plan.rooms[0].rect.z0 - 0.05f - 0.02f;
  layout.objects[kPicture].yaw_deg = 180.0f;
  const scene::HouseValidation v = check(layout, catalog);
  const auto unseen = of(v, scene::HouseCheck::object_not_seen);
  REQUIRE(unseen.size() == 1);
  CHECK(unseen[0].object == kPicture);
  CHECK(v.view_points_m[kPicture].empty());
  CHECK(of(v, scene::HouseCheck::object_hits_wall).empty());
}

TEST_CASE("house validation: a room cut off by an object in its doorway is caught", "[house]") {
  const scene::FurnitureCatalog catalog = box_catalog();
  scene::HouseLayout layout = hand_layout(catalog);
  REQUIRE(layout.plan.doors.size() == 1);
  const scene::Door& door = layout.plan.doors[0];
  layout.objects[kChair].base_m = Vec3f(door.center_xz.x(), 0.0f, door.center_xz.y());
  const scene::HouseValidation v = check(layout, catalog);
  INFO(all_problems(v));
  const auto cut = of(v, scene::HouseCheck::room_cut_off);
  REQUIRE(cut.size() == 1);
  CHECK(cut[0].room == 1);  // the living room (room 0) is the larger
  CHECK(cut[0].detail.find("room 1 (") == 0);
  CHECK(of(v, scene::HouseCheck::object_hits_wall).empty());
}

TEST_CASE("house validation: a bad config names the field", "[house]") {
  scene::HouseValidationConfig config;
  config.view_distance_m = 0.0;
  CHECK_THROWS_WITH(config.validate(), "validation: view_distance_m = 0: must be in (0, 10]");
  config = {};
  config.navmesh.agent_radius_m = -1.0;
  CHECK_THROWS_WITH(config.validate(), "navmesh.agent_radius_m = -1: must be in [0, 5]");
  CHECK(scene::HouseValidationConfig{}.navmesh == sim::goat_navmesh_settings());
}

}  // namespace stegnav::test
