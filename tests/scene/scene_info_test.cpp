// scene_info.json: contents, relations, and the strict reader.
#include "stegnav/scene/scene_info.hpp"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "scene/house_fixtures.hpp"
#include "stegnav/core/error.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

struct HandScene {
  scene::FurnitureCatalog catalog = box_catalog();
  scene::HouseLayout layout = hand_layout(catalog);
  scene::HouseMeshConfig config;
  scene::HouseMesh house = scene::build_house_mesh(layout, catalog, config);
  scene::SceneInfo info = scene::make_scene_info("00000-handmade", layout, house, catalog, config);

  const scene::ObjectInfo& object(int index) const { return *info.find(house.object_instance[index]); }
};

bool lists(const std::vector<scene::ObjectRef>& refs, std::uint32_t id) {
  for (const auto& r : refs) {
    if (r.id == id) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("scene info: rooms, doors and objects of the house", "[house]") {
  const HandScene s;
  CHECK(s.info.scene == "00000-handmade");
  CHECK(s.info.wall_height_m == Approx(2.6));
  REQUIRE(s.info.rooms.size() == 2);
  const scene::RoomInfo& room = s.info.rooms[0];
  const scene::Rect2& rect = s.layout.plan.rooms[0].rect;
  CHECK(room.type == scene::to_string(s.layout.plan.rooms[0].type));
  CHECK(room.area_m2 == Approx(rect.area()));
  REQUIRE(room.polygon_xz.size() == 4);
  CHECK(room.polygon_xz[0] == Vec2f(rect.x0, rect.z0));
  CHECK(room.polygon_xz[2] == Vec2f(rect.x1, rect.z1));
  CHECK(room.floor_id == s.house.room_floor_instance[0]);
  CHECK(s.info.doors.size() == s.layout.plan.doors.size());

  REQUIRE(s.info.objects.size() == 4);
  const scene::ObjectInfo& table = s.object(kTable);
  CHECK(table.category == "table");
  CHECK(table.source == "test");
  CHECK(table.item_id == "test#table");
  CHECK(table.item_name == "Test table");
  CHECK(table.color == "brown");
  CHECK(table.region_id == 0);
  CHECK(table.room_type == room.type);
  CHECK(table.mount == "floor");
  CHECK((table.bounds_m.min_m - s.layout.objects[kTable].bounds_m().min_m).norm() < 1e-5f);
  CHECK((table.bounds_m.max_m - s.layout.objects[kTable].bounds_m().max_m).norm() < 1e-5f);
}

TEST_CASE("scene info: what each object rests on and stands next to", "[house]") {
  const HandScene s;
  const scene::ObjectInfo& table = s.object(kTable);
  const scene::ObjectInfo& vase = s.object(kVase);
  const scene::ObjectInfo& chair = s.object(kChair);
  const scene::ObjectInfo& picture = s.object(kPicture);
  CHECK(table.on == scene::ObjectRef{s.house.room_floor_instance[0], "floor"});
  CHECK(vase.on == scene::ObjectRef{table.id, "table"});
  CHECK(vase.mount == "surface");
  CHECK(picture.on.category == "wall");
  // the wall it hangs on: the north wall of room 0
  const auto boxes = scene::structure_boxes(s.layout.plan, s.config);
  bool found = false;
  for (size_t k = 0; k < boxes.size(); ++k) {
    if (s.house.structure_instance[k] != picture.on.id) continue;
    found = true;
    CHECK(boxes[k].box_m.max_m.z() == Approx(s.layout.plan.rooms[0].rect.z0 + 0.05f));
  }
  CHECK(found);
  // the chair is 10 cm from the table; the vase on the table is not its neighbour
  CHECK(lists(chair.next_to, table.id));
  CHECK(chair.next_to.front() == scene::ObjectRef{table.id, "table"});
  CHECK(lists(table.next_to, chair.id));
  CHECK_FALSE(lists(table.next_to, vase.id));
  CHECK_FALSE(lists(vase.next_to, table.id));
  for (const auto& o : s.info.objects) {
    CHECK(o.next_to.size() <= scene::kMaxNeighbours);
    CHECK_FALSE(lists(o.next_to, o.id));
  }
}

TEST_CASE("scene info: JSON round trip through a file", "[house]") {
  const HandScene s;
  const TempDir dir;
  const std::string path = dir.path("handmade.scene_info.json");
  scene::write_scene_info(path, s.info);
  const scene::SceneInfo back = scene::read_scene_info(path);
  CHECK(scene::scene_info_to_json(back) == scene::scene_info_to_json(s.info));
  REQUIRE(back.objects.size() == s.info.objects.size());
  CHECK(back.objects[1].on == s.info.objects[1].on);
  CHECK(back.objects[2].next_to == s.info.objects[2].next_to);
  CHECK(back.rooms[0].polygon_xz[1].x() == Approx(s.info.rooms[0].polygon_xz[1].x()).margin(1e-4));
}

TEST_CASE("scene info: the reader names a missing, unknown or mistyped field", "[house]") {
  const HandScene s;
  const nlohmann::json good = scene::scene_info_to_json(s.info);
  auto error_of = [](const nlohmann::json& j) -> std::string {
    try {
      scene::scene_info_from_json(j, "x.json");
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  };
  CHECK(error_of(good) == "no error");
  nlohmann::json j = good;
  j["objects"][2]["colour"] = "red";
  CHECK(error_of(j) == "x.json: objects[2].colour: unknown field");
  j = good;
  j["objects"][0].erase("item_id");
  CHECK(error_of(j) == "x.json: objects[0].item_id: missing field");
  j = good;
  j["rooms"][1]["area_m2"] = "big";
  CHECK(error_of(j) == "x.json: rooms[1].area_m2: expected a number, got \"big\"");
  j = good;
  j["objects"][1]["on"]["kind"] = "table";
  CHECK(error_of(j) == "x.json: objects[1].on.kind: unknown field");
  j = good;
  j["objects"][3]["bbox_min"] = {1, 2};
  CHECK(error_of(j) == "x.json: objects[3].bbox_min: expected 3 numbers");
  j = good;
  j["format"] = "something else";
  CHECK(error_of(j).find("x.json: format = \"something else\"") == 0);
  CHECK_THROWS_WITH(scene::read_scene_info("/nonexistent/a.scene_info.json"),
                    "/nonexistent/a.scene_info.json: cannot open file");
}

}  // namespace stegnav::test
