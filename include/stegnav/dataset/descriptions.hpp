#pragma once
// Language goals built from a scene's facts (scene_info.json), in the style
// of GOAT-Bench's lang_desc: "the white refrigerator in the kitchen, next to
// the cabinet and the kitchen counter".
//
// A description is a set of facts about an instance: its category, colour,
// room type, what it stands on, and some neighbours' categories. Another
// instance matches it when every fact holds for it too (the same colour, a
// room of the same type, resting on something of the same category, and
// neighbours of each listed category). describe() starts from category,
// colour and room, then adds what it stands on and its neighbours, each only
// when it rules out an instance still matching, until no other instance of
// the category matches; an instance that stays ambiguous gets none. Then
// neighbours are added up to two, to find it by (still true of it, so the
// description stays unique).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "stegnav/scene/scene_info.hpp"

namespace stegnav::dataset {

struct DescriptionFacts {
  std::string category;             // always
  std::string color;                // "" = not said
  std::string room_type;            // "" = not said
  std::string on_category;          // "floor", "wall" or an object's category; "" = not said
  std::vector<std::string> next_to;  // neighbours' categories, each one a distinct neighbour
};

// True when every fact holds for the object.
bool matches(const scene::ObjectInfo& object, const DescriptionFacts& facts);
// Ids of the scene's objects that match, in id order.
std::vector<std::uint32_t> matching_objects(const scene::SceneInfo& info, const DescriptionFacts& facts);

// Facts that single out `object` among the scene's objects, or nullopt.
std::optional<DescriptionFacts> describe(const scene::SceneInfo& info, const scene::ObjectInfo& object);
// The sentence: "the white refrigerator in the kitchen, standing on the
// floor, next to the cabinet and another refrigerator". Categories are
// written with spaces ("kitchen_counter" -> "kitchen counter").
std::string description_text(const DescriptionFacts& facts);

}  // namespace stegnav::dataset
