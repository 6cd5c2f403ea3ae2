#pragma once
// Furnishing a house of one or more storeys: each storey is furnished as a
// plan of its own (furnish), its objects then set on its floor.
#include <random>

#include "stegnav/scene/catalog.hpp"
#include "stegnav/scene/house_layout.hpp"

namespace stegnav::scene {

// The rooms, doors and walls of one storey as a plan of its own, region
// ids renumbered from 0 in the same order (storey 0 of a one-storey plan is
// the plan itself).
FloorPlan storey_plan_of(const FloorPlan& plan, int storey);

// furnish() storey by storey, in storey order, from the same generator
// state; deterministic. Objects keep the region ids of `plan`.
HouseLayout furnish_house(const FloorPlan& plan, const FurnitureCatalog& catalog, const FurnishConfig& config,
                          std::mt19937_64* rng);

}  // namespace stegnav::scene
