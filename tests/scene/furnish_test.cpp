#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "stegnav/scene/house_layout.hpp"
#include "support/scene_files.hpp"

using namespace stegnav;
using namespace stegnav::scene;

namespace {

HouseLayout layout_for(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const FloorPlan plan = make_floor_plan(FloorPlanConfig{}, &rng);
  return furnish(plan, stegnav::test::primitive_catalog(), FurnishConfig{}, &rng);
}

bool touches_or_overlaps(const Rect2& a, const Rect2& b, float gap) {
  return a.inflated(0.5f * gap).overlaps(b.inflated(0.5f * gap));
}

}  // namespace

TEST_CASE("furniture stands inside its room, off the doorways, without overlaps", "[furnish]") {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const HouseLayout layout = layout_for(seed);
    INFO("seed " << seed);
    REQUIRE_FALSE(layout.objects.empty());
    for (size_t i = 0; i < layout.objects.size(); ++i) {
      const PlacedObject& a = layout.objects[i];
      const Rect2 room = layout.plan.rooms[a.region_id].rect.inflated(-0.05f + 1e-3f);
      CHECK(room.overlaps(a.footprint()));
      CHECK(a.footprint().x0 >= room.x0);
      CHECK(a.footprint().x1 <= room.x1);
      CHECK(a.footprint().z0 >= room.z0);
      CHECK(a.footprint().z1 <= room.z1);
      if (a.mount != Mount::floor) continue;
      for (const Door& door : layout.plan.doors) {
        if (door.room_a != a.region_id && door.room_b != a.region_id) continue;
        // the 0.9 m opening itself stays clear with half a metre either side
        const Rect2 opening = door.along_x
                                  ? Rect2{door.center_xz.x() - 0.45f, door.center_xz.y() - 0.5f,
                                          door.center_xz.x() + 0.45f, door.center_xz.y() + 0.5f}
                                  : Rect2{door.center_xz.x() - 0.5f, door.center_xz.y() - 0.45f,
                                          door.center_xz.x() + 0.5f, door.center_xz.y() + 0.45f};
        CHECK_FALSE(a.footprint().overlaps(opening));
      }
      for (size_t j = i + 1; j < layout.objects.size(); ++j) {
        const PlacedObject& b = layout.objects[j];
        if (b.mount != Mount::floor) continue;
        CHECK_FALSE(a.footprint().inflated(-1e-3f).overlaps(b.footprint().inflated(-1e-3f)));
      }
    }
  }
}

TEST_CASE("free-standing furniture keeps a 0.6 m passage to unrelated furniture", "[furnish]") {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const HouseLayout layout = layout_for(seed);
    for (size_t i = 0; i < layout.objects.size(); ++i) {
      const PlacedObject& a = layout.objects[i];
      // seats around a table or an island stand close to it
      const auto seat = [](const PlacedObject& o) { return o.item->category == "chair" || o.item->category == "stool"; };
      if (a.mount != Mount::floor || a.against_wall || seat(a)) continue;
      if (a.item->category == "rug") continue;
      for (size_t j = 0; j < layout.objects.size(); ++j) {
        const PlacedObject& b = layout.objects[j];
        if (j == i || b.mount != Mount::floor || b.region_id != a.region_id || seat(b)) continue;
        if (b.item->category == "rug") continue;
        INFO("seed " << seed << ": " << a.item->id << " and " << b.item->id);
        CHECK_FALSE(touches_or_overlaps(a.footprint(), b.footprint(), 0.6f - 1e-3f));
      }
    }
  }
}

TEST_CASE("rooms hold what their type calls for", "[furnish]") {
  std::map<RoomType, std::map<std::string, int>> seen;
  std::map<RoomType, int> rooms;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const HouseLayout layout = layout_for(seed);
    for (const Room& room : layout.plan.rooms) ++rooms[room.type];
    std::set<std::pair<int, std::string>> in_room;
    for (const PlacedObject& o : layout.objects) in_room.insert({o.region_id, o.item->category});
    for (const auto& [region, category] : in_room) ++seen[layout.plan.rooms[region].type][category];
  }
  // every bedroom a bed, every bathroom a toilet, every living room a sofa
  CHECK(seen[RoomType::bedroom]["bed"] == rooms[RoomType::bedroom]);
  CHECK(seen[RoomType::bathroom]["toilet"] == rooms[RoomType::bathroom]);
  CHECK(seen[RoomType::living_room]["sofa"] == rooms[RoomType::living_room]);
  CHECK(seen[RoomType::kitchen]["refrigerator"] == rooms[RoomType::kitchen]);
  CHECK(seen[RoomType::living_room]["tv"] > rooms[RoomType::living_room] / 2);
  CHECK(seen[RoomType::bedroom]["nightstand"] > rooms[RoomType::bedroom] / 2);
}

TEST_CASE("objects on surfaces stand on their support's top, a shelf or a seat", "[furnish]") {
  int on_surfaces = 0, on_tops = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const HouseLayout layout = layout_for(seed);
    for (const PlacedObject& o : layout.objects) {
      if (o.mount != Mount::surface) continue;
      ++on_surfaces;
      REQUIRE(o.support >= 0);
      const PlacedObject& s = layout.objects[o.support];
      const CatalogItem& support = *s.item;
      // the top, one of its shelves, or its seat (pillows)
      std::vector<float> levels = support.shelf_heights_m;
      levels.push_back(support.size_m.y());
      if (support.seat_height_m > 0.0f) levels.push_back(support.seat_height_m);
      const float above = o.base_m.y() - s.base_m.y();
      CHECK(std::any_of(levels.begin(), levels.end(), [&](float y) { return std::abs(y - above) < 1e-4f; }));
      on_tops += std::abs(above - support.size_m.y()) < 1e-4f;
      CHECK(o.footprint().x0 >= s.footprint().x0);
      CHECK(o.footprint().x1 <= s.footprint().x1);
      CHECK(o.region_id == s.region_id);
    }
  }
  CHECK(on_surfaces > 30);
  CHECK(on_tops > 30);
}

TEST_CASE("several instances of a category, some of identical appearance", "[furnish]") {
  int identical_pairs = 0, different_pairs = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const HouseLayout layout = layout_for(seed);
    for (size_t i = 0; i < layout.objects.size(); ++i) {
      for (size_t j = i + 1; j < layout.objects.size(); ++j) {
        if (layout.objects[i].item->category != layout.objects[j].item->category) continue;
        (layout.objects[i].item == layout.objects[j].item ? identical_pairs : different_pairs) += 1;
      }
    }
  }
  CHECK(identical_pairs > 30);
  CHECK(different_pairs > 30);
}

TEST_CASE("furnishing is deterministic for a seed", "[furnish]") {
  const HouseLayout a = layout_for(5), b = layout_for(5);
  REQUIRE(a.objects.size() == b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) {
    CHECK(a.objects[i].item->id == b.objects[i].item->id);
    CHECK(a.objects[i].base_m == b.objects[i].base_m);
  }
}
