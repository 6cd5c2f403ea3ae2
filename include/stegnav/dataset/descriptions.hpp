#pragma once
// Language goals in the style of GOAT-Bench's lang_desc, built from a
// scene's geometry (scene_info.json) as seen from the goal's view point:
// "picture located to the right of the cabinet, with a curtain above it",
// "refrigerator in the kitchen. it is located next to the kitchen cabinet
// and the worktop."
//
// Relations. A neighbour is another object of the same room whose box is
// within kNearGap_m of the target's (3D gap); its relation to the target is
// read in the view from `eye_m` (the camera of the goal's best view point),
// as an annotator looking at that picture would say it:
//   on          the target rests on it;
//   below       it rests on the target, or is above it with their footprints
//               overlapping (the target is "below" it);
//   above       the converse;
//   left of /   it is beside the target across the view (the target is "to
//   right of    the left of" a neighbour on its right);
//   in front of / behind   it is behind / in front of the target along the view;
//   next to     none of those, the boxes within kNextToGap_m;
//   near        none of those, farther.
// At most kMaxRelations relations, the support first, then the nearest
// neighbours of distinct categories, larger ones first among the equally near.
//
// Uniqueness. A description is a set of facts: category, optionally colour
// and room type, and its relations' neighbour categories. Another instance
// matches when it has the category, the colour and a room of the type said,
// and for each relation a neighbour of that category (within kNearGap_m,
// "on" its support): the direction words are not relied on, so a
// description that rules out every other instance of its category does so
// from any view. describe() adds relations, then the colour, then the room,
// only while an instance still matches; an instance that stays ambiguous
// gets none. Colour and room are also said, when not needed, at GOAT-Bench's
// rates (kColorRate, kRoomRate: measured on the real val_unseen files).
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "stegnav/core/geometry.hpp"
#include "stegnav/scene/scene_info.hpp"

namespace stegnav::dataset {

constexpr float kNearGap_m = 1.5f;
constexpr float kNextToGap_m = 0.5f;
constexpr size_t kMaxRelations = 3;
constexpr double kColorRate = 0.10;  // descriptions with a colour word, real val_unseen
constexpr double kRoomRate = 0.25;   // said without need (the needed ones bring it to ~31 %)
constexpr double kOnRate = 0.25;     // the support said without need (real: "on" in ~11 %)
constexpr double kDirectionRate = 0.4;  // a side or depth said as such, else as "next to"/"near"
                                        // (real: left/right ~22-36 %, near/next to ~67 %)

struct SpatialRelation {
  std::string relation;  // "on", "below", "above", "left of", "right of", "in front of", "behind", "next to", "near"
  std::uint32_t id = 0;  // the neighbour's instance id
  std::string category;  // the neighbour's
  float gap_m = 0.0f;    // the boxes' 3D gap
};

struct DescriptionFacts {
  std::string category;                    // always
  std::string color;                       // "" = not said
  std::string room_type;                   // "" = not said
  std::vector<SpatialRelation> relations;  // in the order they are said
};

// The target's relations to every neighbour, nearest first (the support first).
std::vector<SpatialRelation> spatial_relations(const scene::SceneInfo& info, const scene::ObjectInfo& target,
                                               const Vec3f& eye_m);

// True when every fact holds for the object (see the top of this file).
bool matches(const scene::SceneInfo& info, const scene::ObjectInfo& object, const DescriptionFacts& facts);
// Ids of the scene's objects that match, in id order.
std::vector<std::uint32_t> matching_objects(const scene::SceneInfo& info, const DescriptionFacts& facts);

// Facts that single out `target` among the scene's objects, or nullopt.
// Deterministic for the generator state.
std::optional<DescriptionFacts> describe(const scene::SceneInfo& info, const scene::ObjectInfo& target,
                                         const Vec3f& eye_m, std::mt19937_64* rng);

// The text, in one of several phrasings and orders drawn from rng; a side
// or depth relation is said as such with kDirectionRate, else by nearness
// ("next to" within kNextToGap_m, "near" beyond), which is as true
// ("nightstand located to the right of the lamp and below the bed.", "the
// white pillow in the bedroom. it is on the bed, next to the nightstand.").
// Categories are written with spaces.
std::string description_text(const DescriptionFacts& facts, std::mt19937_64* rng);

}  // namespace stegnav::dataset
