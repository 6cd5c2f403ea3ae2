// Language goals: relations read from the geometry as seen from the view
// point, unique within their scene, in several phrasings.
#include <catch2/catch.hpp>

#include <set>
#include <sstream>

#include "dataset/generated_scenes.hpp"
#include "stegnav/dataset/descriptions.hpp"
#include "stegnav/scene/scene_info.hpp"

namespace stegnav::test {
namespace {

using namespace stegnav::dataset;

Box3f box(float x0, float y0, float z0, float x1, float y1, float z1) {
  Box3f b;
  b.min_m = Vec3f(x0, y0, z0);
  b.max_m = Vec3f(x1, y1, z1);
  return b;
}

scene::ObjectInfo object(std::uint32_t id, const char* category, const Box3f& bounds, const char* color = "brown",
                         int region = 0, const char* room = "bedroom") {
  scene::ObjectInfo o;
  o.id = id;
  o.category = category;
  o.bounds_m = bounds;
  o.color = color;
  o.region_id = region;
  o.room_type = room;
  o.mount = "floor";
  o.on = {100, "floor"};
  return o;
}

std::string relation_to(const std::vector<SpatialRelation>& relations, std::uint32_t id) {
  for (const SpatialRelation& r : relations) {
    if (r.id == id) return r.relation;
  }
  return "(none)";
}

size_t words(const std::string& text) {
  std::istringstream in(text);
  size_t n = 0;
  for (std::string w; in >> w;) ++n;
  return n;
}

}  // namespace

TEST_CASE("descriptions: relations as seen from the view point", "[dataset]") {
  scene::SceneInfo info;
  // a nightstand at the origin, looked at from 2 m along +z (the view looks -z, +x is right)
  info.objects = {object(1, "nightstand", box(-0.25f, 0.0f, -0.25f, 0.25f, 0.6f, 0.25f)),
                  object(2, "bed", box(0.4f, 0.0f, -1.0f, 2.4f, 0.5f, 1.0f)),        // on its right
                  object(3, "lamp", box(-0.1f, 0.6f, -0.1f, 0.1f, 1.0f, 0.1f)),      // stands on it
                  object(4, "wardrobe", box(-0.5f, 0.0f, -2.0f, 0.5f, 2.0f, -1.2f)),  // behind it in the view
                  object(5, "picture", box(-2.0f, 1.2f, -0.1f, -1.4f, 1.8f, 0.0f)),   // on its left
                  object(6, "chair", box(5.0f, 0.0f, 5.0f, 5.5f, 0.9f, 5.5f))};        // too far
  info.objects[2].mount = "surface";
  info.objects[2].on = {1, "nightstand"};
  const Vec3f eye(0.0f, 1.5f, 2.0f);
  const std::vector<SpatialRelation> relations = spatial_relations(info, info.objects[0], eye);
  CHECK(relation_to(relations, 2) == "left of");      // the bed is on its right
  CHECK(relation_to(relations, 3) == "below");        // the lamp rests on it
  CHECK(relation_to(relations, 4) == "in front of");  // the wardrobe is behind it
  CHECK(relation_to(relations, 5) == "right of");
  CHECK(relation_to(relations, 6) == "(none)");
  // seen from the other side, left and right swap
  const std::vector<SpatialRelation> back = spatial_relations(info, info.objects[0], Vec3f(0.0f, 1.5f, -4.0f));
  CHECK(relation_to(back, 2) == "right of");
  CHECK(relation_to(back, 4) == "behind");
  // the lamp is on the nightstand
  CHECK(relation_to(spatial_relations(info, info.objects[2], eye), 1) == "on");
}

TEST_CASE("descriptions: facts are added until no other instance matches", "[dataset]") {
  scene::SceneInfo info;
  info.objects = {object(1, "chair", box(0.0f, 0.0f, 0.0f, 0.5f, 0.9f, 0.5f), "red"),
                  object(2, "table", box(0.7f, 0.0f, 0.0f, 1.7f, 0.75f, 1.0f)),
                  object(3, "chair", box(4.0f, 0.0f, 0.0f, 4.5f, 0.9f, 0.5f), "red"),
                  object(4, "desk", box(4.7f, 0.0f, 0.0f, 5.7f, 0.75f, 1.0f))};
  const Vec3f eye(0.25f, 1.5f, 3.0f);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    std::mt19937_64 rng(seed);
    const auto facts = describe(info, info.objects[0], eye, &rng);
    REQUIRE(facts);
    INFO(description_text(*facts, &rng));
    CHECK(matching_objects(info, *facts) == std::vector<std::uint32_t>{1});
    bool table = false;
    for (const SpatialRelation& r : facts->relations) table = table || r.category == "table";
    CHECK(table);  // the one fact that tells the chairs apart
  }
  // a third red chair by another table cannot be told from the first
  info.objects.push_back(object(5, "chair", box(8.0f, 0.0f, 0.0f, 8.5f, 0.9f, 0.5f), "red"));
  info.objects.push_back(object(6, "table", box(8.7f, 0.0f, 0.0f, 9.7f, 0.75f, 1.0f)));
  std::mt19937_64 rng(1);
  CHECK_FALSE(describe(info, info.objects[0], eye, &rng).has_value());
  // ... unless it is in another room, which the description then names
  info.objects[4].region_id = info.objects[5].region_id = 1;
  info.objects[4].room_type = info.objects[5].room_type = "office";
  const auto by_room = describe(info, info.objects[0], eye, &rng);
  REQUIRE(by_room);
  CHECK(by_room->room_type == "bedroom");
}

TEST_CASE("descriptions: several phrasings, GOAT-Bench's lengths", "[dataset]") {
  scene::SceneInfo info;
  info.objects = {object(1, "picture", box(0.0f, 1.2f, 0.0f, 0.6f, 1.8f, 0.05f)),
                  object(2, "cabinet", box(0.8f, 0.0f, 0.0f, 1.6f, 0.9f, 0.5f)),
                  object(3, "plant", box(0.0f, 0.0f, 0.1f, 0.4f, 0.8f, 0.5f))};
  std::set<std::string> texts;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    std::mt19937_64 rng(seed);
    const auto facts = describe(info, info.objects[0], Vec3f(0.3f, 1.5f, 2.0f), &rng);
    REQUIRE(facts);
    const std::string text = description_text(*facts, &rng);
    INFO(text);
    CHECK(text.find("picture") != std::string::npos);
    CHECK(words(text) >= 3);
    CHECK(words(text) <= 30);
    texts.insert(text);
  }
  CHECK(texts.size() >= 8);
}

TEST_CASE("descriptions: every description of generated scenes singles out its instance", "[dataset]") {
  const GeneratedScenes& scenes = generated_scenes(21, 3);
  size_t described = 0, objects = 0, with_relation = 0;
  for (const std::string& folder : scenes.folders) {
    const std::string name = folder.substr(folder.rfind('-') + 1);
    const scene::SceneInfo info = scene::read_scene_info(folder + "/" + name + ".scene_info.json");
    std::mt19937_64 rng(7);
    for (const scene::ObjectInfo& object : info.objects) {
      ++objects;
      const Vec3f eye = object.bounds_m.center_m() + Vec3f(1.5f, 1.0f, 1.5f);
      const auto facts = describe(info, object, eye, &rng);
      if (!facts) continue;
      ++described;
      with_relation += facts->relations.empty() ? 0 : 1;
      INFO(info.scene << ": " << description_text(*facts, &rng));
      CHECK(matching_objects(info, *facts) == std::vector<std::uint32_t>{object.id});
    }
  }
  INFO(described << " of " << objects << " objects described, " << with_relation << " with a relation");
  CHECK(described * 2 > objects);
  CHECK(with_relation * 10 >= described * 8);
}

}  // namespace stegnav::test
