#pragma once
// Private to src/scene: plausible floor and wall colours for each room,
// varied by a seed.
#include <cstdint>
#include <string>

#include "stegnav/core/geometry.hpp"
#include "stegnav/scene/floor_plan.hpp"

namespace stegnav::scene {

struct Paint {
  std::string name;  // material name, e.g. "floor oak", "wall sage"
  Vec3f base_color;  // linear, in [0, 1]
};

// Wood for living rooms, bedrooms, offices, dining rooms and hallways; tiles
// for kitchens, bathrooms and laundry rooms. Deterministic in (seed, region).
Paint floor_paint(RoomType type, std::uint64_t seed, int region_id);
// Wall paint of a room; bathrooms and kitchens lean to light tones.
Paint wall_paint(RoomType type, std::uint64_t seed, int region_id);
// Ceilings are white everywhere.
Paint ceiling_paint();

}  // namespace stegnav::scene
