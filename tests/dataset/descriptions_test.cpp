// Language goals: built from scene facts, and unique within their scene.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "dataset/generated_scenes.hpp"
#include "stegnav/dataset/descriptions.hpp"
#include "stegnav/scene/scene_info.hpp"

namespace stegnav::test {
namespace {

using namespace stegnav::dataset;

scene::ObjectInfo object(std::uint32_t id, const char* category, const char* color, const char* room,
                         const char* on, std::vector<scene::ObjectRef> next_to = {}) {
  scene::ObjectInfo o;
  o.id = id;
  o.category = category;
  o.color = color;
  o.room_type = room;
  o.on = {0, on};
  o.next_to = std::move(next_to);
  return o;
}

}  // namespace

TEST_CASE("descriptions: GOAT-Bench's style from category, colour, room and neighbours", "[dataset]") {
  scene::SceneInfo info;
  info.objects = {object(1, "refrigerator", "white", "kitchen", "floor", {{2, "cabinet"}, {3, "kitchen_counter"}}),
                  object(2, "cabinet", "brown", "kitchen", "floor"), object(3, "kitchen_counter", "brown", "kitchen", "floor")};
  const auto facts = describe(info, info.objects[0]);
  REQUIRE(facts);
  CHECK(description_text(*facts) == "the white refrigerator in the kitchen, next to the cabinet and the kitchen counter");
  CHECK(matching_objects(info, *facts) == std::vector<std::uint32_t>{1});
}

TEST_CASE("descriptions: facts are added until no other instance matches", "[dataset]") {
  scene::SceneInfo info;
  info.objects = {object(1, "chair", "red", "kitchen", "floor", {{3, "table"}}),
                  object(2, "chair", "red", "kitchen", "floor", {{4, "chair"}, {5, "desk"}}),
                  object(4, "chair", "blue", "kitchen", "floor"),
                  object(6, "chair", "red", "bedroom", "floor")};
  const auto first = describe(info, info.objects[0]);
  REQUIRE(first);
  CHECK(description_text(*first) == "the red chair in the kitchen, next to the table");
  const auto second = describe(info, info.objects[1]);
  REQUIRE(second);
  CHECK(description_text(*second) == "the red chair in the kitchen, next to another chair and the desk");
  CHECK(matching_objects(info, *second) == std::vector<std::uint32_t>{2});
  // two identical chairs with nothing to tell them apart get no description
  info.objects.push_back(object(7, "chair", "red", "bedroom", "floor"));
  CHECK_FALSE(describe(info, info.objects[3]).has_value());
  // what it stands on, when that tells
  info.objects.push_back(object(8, "vase", "white", "bedroom", "table"));
  info.objects.push_back(object(9, "vase", "white", "bedroom", "floor"));
  const auto vase = describe(info, info.objects[5]);
  REQUIRE(vase);
  CHECK(description_text(*vase) == "the white vase in the bedroom, on the table");
}

TEST_CASE("descriptions: every description of generated scenes singles out its instance", "[dataset]") {
  const GeneratedScenes& scenes = generated_scenes(21, 3);
  size_t described = 0, objects = 0;
  for (const std::string& folder : scenes.folders) {
    const std::string name = folder.substr(folder.rfind('-') + 1);
    const scene::SceneInfo info = scene::read_scene_info(folder + "/" + name + ".scene_info.json");
    for (const scene::ObjectInfo& object : info.objects) {
      ++objects;
      const auto facts = describe(info, object);
      if (!facts) continue;
      ++described;
      INFO(info.scene << ": " << description_text(*facts));
      CHECK(matching_objects(info, *facts) == std::vector<std::uint32_t>{object.id});
    }
  }
  INFO(described << " of " << objects << " objects described");
  CHECK(described * 2 > objects);
}

}  // namespace stegnav::test
