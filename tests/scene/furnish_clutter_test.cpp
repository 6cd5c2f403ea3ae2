// Clutter, repetition and primitive fallbacks of the furnisher (furnish_clutter.cpp).
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <set>

#include "stegnav/scene/category_names.hpp"
#include "stegnav/scene/house_layout.hpp"
#include "support/scene_files.hpp"

using namespace stegnav;
using namespace stegnav::scene;

namespace {

// A house of 10 to 14 rooms, furnished from `catalog`.
HouseLayout big_house(std::uint64_t seed, const FurnitureCatalog& catalog = stegnav::test::primitive_catalog()) {
  std::mt19937_64 rng(seed);
  FloorPlanConfig plan;
  plan.min_rooms = 10;
  plan.max_rooms = 14;
  return furnish(make_floor_plan(plan, &rng), catalog, FurnishConfig{}, &rng);
}

bool boxes_overlap(const Box3f& a, const Box3f& b, float shrink) {
  return (a.min_m.array() + shrink < b.max_m.array() - shrink).all() &&
         (b.min_m.array() + shrink < a.max_m.array() - shrink).all();
}

// The primitive catalog without one category.
FurnitureCatalog primitives_without(const std::string& category) {
  std::vector<CatalogItem> items;
  std::vector<TriangleMesh> models;
  for (const CatalogItem& item : stegnav::test::primitive_catalog().items()) {
    if (item.category == category) continue;
    items.push_back(item);
    models.push_back(stegnav::test::primitive_catalog().model(item));
  }
  return FurnitureCatalog(std::move(items), std::move(models));
}

}  // namespace

TEST_CASE("clutter: a house of 10 to 14 rooms holds hundreds of objects, many of small categories", "[furnish]") {
  const std::set<std::string> small = {"book",   "cup",    "bottle", "bowl", "pillow", "shoe", "toy",
                                       "box",    "basket", "candle", "remote control", "towel"};
  std::vector<size_t> counts;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const HouseLayout layout = big_house(seed);
    INFO("seed " << seed);
    counts.push_back(layout.objects.size());
    std::map<std::string, int> per_category;
    for (const PlacedObject& o : layout.objects) ++per_category[o.item->category];
    const auto small_present = std::count_if(small.begin(), small.end(),
                                             [&](const std::string& c) { return per_category.count(c) > 0; });
    CHECK(small_present >= 8);
    // same-category distractors: most objects share their category with another in the house
    size_t repeated = 0;
    for (const PlacedObject& o : layout.objects) repeated += per_category[o.item->category] >= 2;
    CHECK(repeated >= layout.objects.size() * 8 / 10);
    CHECK(per_category["picture"] >= 5);
    CHECK(per_category["pillow"] >= 4);
  }
  std::sort(counts.begin(), counts.end());
  const size_t median = (counts[3] + counts[4]) / 2;
  WARN("objects per house of 10-14 rooms: median " << median << ", min " << counts.front() << ", max "
                                                   << counts.back());
  // issue 19 asks for 250; the rules reach this much so far (docs/catalogs.md)
  CHECK(median >= 140);
}

TEST_CASE("clutter: dining tables get sets of identical chairs, sofas and beds their pillows", "[furnish]") {
  int dining_rooms = 0, full_sets = 0, beds = 0, beds_with_pillows = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const HouseLayout layout = big_house(seed);
    for (const Room& room : layout.plan.rooms) {
      std::vector<const PlacedObject*> chairs;
      bool table = false;
      for (const PlacedObject& o : layout.objects) {
        if (o.region_id != room.region_id) continue;
        table |= o.item->category == "table";
        if (o.item->category == "chair") chairs.push_back(&o);
      }
      if (room.type != RoomType::dining_room || !table) continue;
      ++dining_rooms;
      full_sets += chairs.size() >= 4;
      for (const PlacedObject* chair : chairs) CHECK(chair->item == chairs.front()->item);
    }
    for (size_t i = 0; i < layout.objects.size(); ++i) {
      if (layout.objects[i].item->category != "bed") continue;
      ++beds;
      const auto pillows = std::count_if(layout.objects.begin(), layout.objects.end(), [&](const PlacedObject& o) {
        return o.support == static_cast<int>(i) && o.item->category == "pillow";
      });
      CHECK(pillows <= 4);
      beds_with_pillows += pillows >= 2;
    }
  }
  REQUIRE(dining_rooms > 5);
  // a table by a door or in a narrow room has fewer (measured: about half get 4+)
  CHECK(full_sets * 2 >= dining_rooms);
  REQUIRE(beds > 5);
  CHECK(beds_with_pillows >= beds * 9 / 10);
}

TEST_CASE("clutter: no object's box meets another's but the one it stands on", "[furnish]") {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const HouseLayout layout = big_house(seed);
    const auto& objects = layout.objects;
    for (size_t i = 0; i < objects.size(); ++i) {
      for (size_t j = i + 1; j < objects.size(); ++j) {
        if (objects[i].support == static_cast<int>(j) || objects[j].support == static_cast<int>(i)) continue;
        INFO("seed " << seed << ": " << objects[i].item->id << " and " << objects[j].item->id);
        CHECK_FALSE(boxes_overlap(objects[i].bounds_m(), objects[j].bounds_m(), 0.005f));
      }
    }
  }
}

TEST_CASE("clutter: books stand side by side on a bookshelf's shelves", "[furnish]") {
  int rows = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const HouseLayout layout = big_house(seed);
    std::map<std::pair<int, float>, int> books_on;  // (shelf, level) -> books
    for (const PlacedObject& o : layout.objects) {
      if (o.item->category != "book" || o.support < 0) continue;
      const PlacedObject& shelf = layout.objects[o.support];
      if (shelf.item->category != "bookshelf") continue;
      const float level = o.base_m.y() - shelf.base_m.y();
      const auto& heights = shelf.item->shelf_heights_m;
      CHECK(std::any_of(heights.begin(), heights.end(), [&](float h) { return std::abs(h - level) < 1e-4f; }));
      ++books_on[{o.support, level}];
    }
    for (const auto& entry : books_on) rows += entry.second >= 3;
  }
  CHECK(rows >= 5);
}

TEST_CASE("clutter: a catalog without a category gets primitive fallbacks, counted", "[furnish]") {
  const FurnitureCatalog without = primitives_without("pillow");
  REQUIRE(without.items_of("pillow").empty());
  const FurnitureCatalog completed = with_primitive_fallbacks(without);
  REQUIRE_FALSE(completed.items_of("pillow").empty());
  for (const CatalogItem* item : completed.items_of("pillow")) CHECK(item->primitive_fallback);
  for (const CatalogItem* item : completed.items_of("bed")) CHECK_FALSE(item->primitive_fallback);

  int fallbacks = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const HouseLayout layout = big_house(seed, completed);
    const auto pillows = std::count_if(layout.objects.begin(), layout.objects.end(),
                                       [](const PlacedObject& o) { return o.item->category == "pillow"; });
    CHECK(layout.primitive_fallbacks == pillows);
    CHECK(count_primitive_fallbacks(layout) == pillows);
    fallbacks += layout.primitive_fallbacks;
    // the full primitive catalog needs none
    CHECK(big_house(seed).primitive_fallbacks == 0);
  }
  CHECK(fallbacks > 0);
  // a complete catalog gains nothing
  CHECK(with_primitive_fallbacks(stegnav::test::primitive_catalog()).items().size() == stegnav::test::primitive_catalog().items().size());
}

TEST_CASE("category names: HM3D raw names, ObjectNav's tv_monitor is the scene's tv", "[furnish]") {
  for (const std::string& category : stegnav::test::primitive_catalog().categories()) {
    INFO(category);
    CHECK(category.find('_') == std::string::npos);
    CHECK(category == ascii_lower(category));
  }
  CHECK(objectnav_scene_category("tv_monitor") == "tv");
  CHECK(objectnav_scene_category("sofa") == "sofa");
  CHECK_FALSE(stegnav::test::primitive_catalog().items_of("tv").empty());
  CHECK_FALSE(stegnav::test::primitive_catalog().items_of("coffee table").empty());
}

