#pragma once
// Private to src/scene: from where on the navmesh an object is seen
// (check (a) of house_validation.hpp).
#include <cstdint>
#include <vector>

#include "stegnav/scene/house_validation.hpp"

namespace stegnav::scene {

// Feet positions (up to config.view_points_kept) of navmesh points (5 cm
// lattice) on the largest island within config.view_distance_m of box_m
// (seen from above, outside its footprint) from whose camera a ray to a
// point of the box first hits `instance`. Deterministic; empty when no tried
// candidate sees it.
std::vector<Vec3f> view_points_of(const sim::RayCaster& caster, const sim::NavMesh& navmesh, const Box3f& box_m,
                                  std::uint32_t instance, const HouseValidationConfig& config);

}  // namespace stegnav::scene
