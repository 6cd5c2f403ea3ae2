#include "shading_table.hpp"

namespace stegnav::sim {

ShadingTable::ShadingTable(const SceneAsset& asset) {
  const TriangleMesh& mesh = asset.mesh;
  materials.reserve(mesh.materials.size());
  for (const Material& source : mesh.materials) {
    ShadedMaterial material;
    for (int c = 0; c < 3; ++c) material.base_rgb[c] = source.base_color[c];
    if (source.texture >= 0) {
      const RgbImage& image = mesh.textures[static_cast<size_t>(source.texture)].image;
      if (!image.empty()) {
        material.texels = image.data();
        material.texture_width = image.width();
        material.texture_height = image.height();
      }
    }
    materials.push_back(material);
  }

  const bool has_uv = !mesh.uvs.empty();
  tags.resize(mesh.triangle_count());
  uvs.resize(mesh.triangle_count());
  for (size_t t = 0; t < tags.size(); ++t) {
    TriangleUv& uv_corners = uvs[t];
    float* corners[3] = {uv_corners.uv0, uv_corners.uv1, uv_corners.uv2};
    for (int k = 0; k < 3; ++k) {
      const Vec2f uv = has_uv ? mesh.uvs[mesh.indices[3 * t + k]] : Vec2f::Zero();
      corners[k][0] = uv.x();
      corners[k][1] = uv.y();
    }
    tags[t].material = mesh.triangle_material[t];
    tags[t].instance = asset.instance_of_triangle(t);
  }
}

}  // namespace stegnav::sim
