#include "stegnav/core/mesh.hpp"

#include "stegnav/core/error.hpp"

namespace stegnav {

Box3f TriangleMesh::bounds() const {
  Box3f box;
  for (const Vec3f& p : positions_m) box.extend(p);
  return box;
}

void TriangleMesh::append(const TriangleMesh& other) {
  const auto vertex_offset = static_cast<std::uint32_t>(positions_m.size());
  const auto material_offset = static_cast<std::uint32_t>(materials.size());
  const int texture_offset = static_cast<int>(textures.size());
  const bool had_vertices = !positions_m.empty();

  auto merge_attribute = [&](auto& mine, const auto& theirs, const auto& fill) {
    if (mine.empty() && theirs.empty()) return;
    if (mine.empty() && had_vertices) mine.assign(vertex_offset, fill);
    if (theirs.empty()) {
      mine.insert(mine.end(), other.positions_m.size(), fill);
    } else {
      mine.insert(mine.end(), theirs.begin(), theirs.end());
    }
  };
  merge_attribute(uvs, other.uvs, Vec2f::Zero().eval());
  merge_attribute(colors, other.colors, Vec3f::Ones().eval());
  positions_m.insert(positions_m.end(), other.positions_m.begin(), other.positions_m.end());
  for (std::uint32_t index : other.indices) indices.push_back(index + vertex_offset);
  for (std::uint32_t material : other.triangle_material) {
    triangle_material.push_back(material + material_offset);
  }
  for (Material material : other.materials) {
    if (material.texture >= 0) material.texture += texture_offset;
    materials.push_back(material);
  }
  textures.insert(textures.end(), other.textures.begin(), other.textures.end());
}

void TriangleMesh::validate(const std::string& what) const {
  if (indices.size() % 3 != 0) throw Error(cat(what, ": index count is not a multiple of 3"));
  for (std::uint32_t index : indices) {
    if (index >= positions_m.size()) {
      throw Error(cat(what, ": index ", index, " past the vertex count ", positions_m.size()));
    }
  }
  if (!uvs.empty() && uvs.size() != positions_m.size()) {
    throw Error(cat(what, ": ", uvs.size(), " UVs for ", positions_m.size(), " vertices"));
  }
  if (!colors.empty() && colors.size() != positions_m.size()) {
    throw Error(cat(what, ": ", colors.size(), " colours for ", positions_m.size(), " vertices"));
  }
  if (triangle_material.size() != triangle_count()) {
    throw Error(cat(what, ": ", triangle_material.size(), " triangle materials for ",
                    triangle_count(), " triangles"));
  }
  for (std::uint32_t material : triangle_material) {
    if (material >= materials.size()) throw Error(cat(what, ": material index ", material, " out of range"));
  }
  for (const Material& material : materials) {
    if (material.texture >= static_cast<int>(textures.size())) {
      throw Error(cat(what, ": material '", material.name, "' names a missing texture"));
    }
  }
}

}  // namespace stegnav
