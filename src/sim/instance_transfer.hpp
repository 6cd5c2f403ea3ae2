#pragma once
// Private to src/sim: giving every render triangle the instance id of the
// semantic-mesh triangle at the same place.
#include <cstdint>
#include <string>
#include <vector>

#include "stegnav/core/mesh.hpp"
#include "stegnav/sim/semantic_txt.hpp"

namespace stegnav::sim {

// Instance id of each semantic-mesh triangle, from its vertex colours (the
// colour most of its three vertices carry) looked up in the annotations.
std::vector<std::uint32_t> semantic_triangle_ids(const TriangleMesh& semantic_mesh,
                                                 const sim::SemanticAnnotations& annotations);

// For each render triangle, the id of the semantic triangle with the same
// centroid (exact match to 1 mm), else of the nearest semantic triangle to its
// centroid within max_distance_m, else 0.
std::vector<std::uint32_t> transfer_instances(const TriangleMesh& render_mesh,
                                              const TriangleMesh& semantic_mesh,
                                              const std::vector<std::uint32_t>& semantic_ids,
                                              float max_distance_m = 0.05f);

}  // namespace stegnav::sim
