#pragma once
// Private to src/sim: per-triangle data the ray-casting renderer needs at a
// hit. Every hit reads the 8-byte tag; only textured materials read the UVs,
// so an untextured hit touches a quarter of the memory.
#include <cstdint>
#include <vector>

#include "stegnav/core/mesh.hpp"
#include "stegnav/sim/scene_asset.hpp"

namespace stegnav::sim {

struct TriangleTag {
  std::uint32_t material;  // index into ShadingTable::materials
  std::uint32_t instance;  // semantic instance id, 0 = none
};

struct TriangleUv {
  float uv0[2], uv1[2], uv2[2];  // texture coordinates of the three corners
};

struct ShadedMaterial {
  float base_rgb[3];                 // base colour factor in [0, 1]
  const std::uint8_t* texels = nullptr;  // RGB8 texture, or nullptr
  int texture_width = 0;
  int texture_height = 0;
};

struct ShadingTable {
  explicit ShadingTable(const SceneAsset& asset);
  std::vector<TriangleTag> tags;
  std::vector<TriangleUv> uvs;
  std::vector<ShadedMaterial> materials;  // points into the asset's textures
};

}  // namespace stegnav::sim
