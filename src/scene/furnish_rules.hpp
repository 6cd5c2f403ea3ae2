#pragma once
// Private to src/scene: what furniture each room type holds and how it is placed.
#include <vector>

#include "stegnav/scene/floor_plan.hpp"

namespace stegnav::scene {

enum class Placement {
  wall,          // back against a wall, front into the room
  center,        // free-standing, a passage all round
  rug,           // flat on the floor in the open, others may not overlap it
  facing,        // against the wall opposite `relation` (a TV stand facing the sofa)
  beside,        // against the same wall, left and right of `relation` (nightstands by the bed)
  around,        // facing `relation` on its sides (chairs around a table)
  in_front,      // one facing `relation` from the room side (a chair at a desk)
  on_surface,    // on top of an object of category `relation` (each of the count on a random one)
  on_shelf,      // a row side by side on one shelf of each `relation` (books in a bookcase)
  on_seat,       // on the seat of each `relation`, against its back (pillows on sofas, beds)
  hang,          // on a wall at eye height, or at the item's elevation (pictures, clocks, rods)
};

struct FurnitureRule {
  // HM3D raw names ("coffee table"), alternatives separated by '|': the
  // first the catalog has is used
  const char* categories;
  Placement placement;
  float probability;       // chance that the rule applies at all
  int min_count, max_count;  // how many, when it applies (on_shelf, on_seat: on each support)
  const char* relation;    // partner or support categories ('|' alternatives), or nullptr
  bool identical;          // every copy uses one catalog item (same appearance)
};

const std::vector<FurnitureRule>& furniture_rules(RoomType type);

}  // namespace stegnav::scene
