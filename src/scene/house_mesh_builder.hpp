#pragma once
// Private to src/scene: appending boxes, quads and catalog models to one
// TriangleMesh while recording each triangle's instance id. Materials are
// shared by name, and a model's materials and textures are added once
// however often it is placed.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "stegnav/core/mesh.hpp"

namespace stegnav::scene {

// Faces of an axis-aligned box, in this order.
enum BoxFace { neg_x = 0, pos_x, neg_y, pos_y, neg_z, pos_z };
constexpr unsigned kAllFaces = 0x3F;
constexpr unsigned face_bit(BoxFace face) { return 1u << face; }

class HouseMeshBuilder {
 public:
  // Index of the untextured material `name`, added with `base_color` the
  // first time it is asked for.
  std::uint32_t material(const std::string& name, const Vec3f& base_color);

  // The quad p0 p1 p2 p3 (counter-clockwise seen from its front) as two
  // triangles, with planar UVs in metres.
  void quad(const Vec3f& p0, const Vec3f& p1, const Vec3f& p2, const Vec3f& p3, std::uint32_t material,
            std::uint32_t instance);
  // The faces of the box picked by `faces` (bits of BoxFace), facing out,
  // each face with its own material.
  void box(const Box3f& box_m, const std::array<std::uint32_t, 6>& face_material, unsigned faces,
           std::uint32_t instance);
  // A model turned by yaw_deg about +y, then moved by offset_m. `key`
  // identifies the model: its materials and textures are added on first use
  // and shared afterwards.
  void model(const TriangleMesh& model, const void* key, float yaw_deg, const Vec3f& offset_m,
             std::uint32_t instance);

  // The mesh (UVs dropped when nothing is textured) and the instance of
  // every triangle; the builder is left empty.
  TriangleMesh take_mesh();
  std::vector<std::uint32_t> take_instances();

 private:
  std::uint32_t add_vertex(const Vec3f& p_m, const Vec2f& uv);
  void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t material,
                    std::uint32_t instance);

  TriangleMesh mesh_;
  std::vector<std::uint32_t> instances_;
  std::map<std::string, std::uint32_t> material_by_name_;
  std::map<const void*, std::uint32_t> material_offset_by_model_;
};

}  // namespace stegnav::scene
