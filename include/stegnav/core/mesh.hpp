#pragma once
// An indexed triangle mesh with materials: what the scene stage writes and the
// simulator loads. Plain data, no third-party types.
#include <cstdint>
#include <string>
#include <vector>

#include "stegnav/core/geometry.hpp"
#include "stegnav/core/image.hpp"

namespace stegnav {

struct Texture {
  std::string name;  // file name or "*N" for a texture embedded in a glb
  RgbImage image;
};

struct Material {
  std::string name;
  Vec3f base_color = Vec3f::Ones();  // linear factor in [0, 1], multiplied with the texture
  int texture = -1;                  // index into TriangleMesh::textures, -1 = none
};

struct TriangleMesh {
  std::vector<Vec3f> positions_m;     // one per vertex (in metres)
  std::vector<Vec2f> uvs;             // one per vertex, or empty
  std::vector<Vec3f> colors;          // vertex colours in [0, 1], one per vertex, or empty
  std::vector<std::uint32_t> indices;  // three per triangle
  std::vector<std::uint32_t> triangle_material;  // one per triangle, index into materials
  std::vector<Material> materials;
  std::vector<Texture> textures;

  size_t triangle_count() const { return indices.size() / 3; }
  size_t vertex_count() const { return positions_m.size(); }
  Box3f bounds() const;
  // Appends `other`, re-indexing its vertices, materials and textures.
  void append(const TriangleMesh& other);
  // Throws stegnav::Error (prefixed by `what`) when indices or per-vertex
  // arrays are inconsistent.
  void validate(const std::string& what) const;
};

}  // namespace stegnav
