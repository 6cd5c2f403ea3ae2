#pragma once
// A loaded scene: immutable after loading and shared read-only by every
// worker thread (per-episode state lives in AgentBody / Simulator).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "stegnav/core/mesh.hpp"
#include "stegnav/sim/semantic_txt.hpp"

namespace stegnav::sim {

struct SceneAsset {
  std::string name;        // scene name, e.g. "00800-TEEsavR23oF"
  std::string mesh_path;   // the render mesh file
  TriangleMesh mesh;       // render mesh in world coordinates (y up, metres)
  // Semantic instance id of every render triangle (0 = unknown); empty when
  // the scene has no semantic annotations.
  std::vector<std::uint32_t> triangle_instance;
  sim::SemanticAnnotations semantics;
  Box3f bounds;

  std::uint32_t instance_of_triangle(size_t triangle) const {
    return triangle_instance.empty() ? 0u : triangle_instance[triangle];
  }
};

using SceneAssetPtr = std::shared_ptr<const SceneAsset>;

}  // namespace stegnav::sim
