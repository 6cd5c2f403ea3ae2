#pragma once
// Private to src/scene: the pieces floor plans are made of.
#include <random>
#include <vector>

#include "floor_plan_walls.hpp"
#include "stegnav/scene/floor_plan.hpp"

namespace stegnav::scene {

float uniform(std::mt19937_64* rng, float lo, float hi);
float snap(float v, float step);

// Splits `footprint` (the largest splittable rectangle along its longer
// side, at 35-65 %, snapped to 5 cm) until there are `count` rectangles or
// none can be split without a side below min_side.
std::vector<Rect2> partition(const Rect2& footprint, int count, float min_side, std::mt19937_64* rng);

// Room types in the order rooms get them: one storey, the ground floor of a
// house of several, its upper floors.
extern const std::vector<RoomType> kSingleStoreyOrder;
extern const std::vector<RoomType> kGroundFloorOrder;
extern const std::vector<RoomType> kUpperFloorOrder;

// Types by count from `order`, matched to the rooms by size (the living room
// the largest, bathrooms the smallest); hallways keep their type.
void assign_types(std::vector<Room>* rooms, const std::vector<RoomType>& order);

// Bathrooms and laundry rooms: doors never lead through them.
bool is_leaf_type(RoomType t);

// A random spanning tree of doors over the shared edges from rooms[0],
// never passing through a leaf room, then extra doors between other rooms.
// Throws stegnav::Error when the rooms cannot all be connected.
std::vector<Door> make_doors(const std::vector<Room>& rooms, const std::vector<SharedEdge>& edges,
                             const FloorPlanConfig& config, std::mt19937_64* rng);

}  // namespace stegnav::scene
