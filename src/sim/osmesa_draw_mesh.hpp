#pragma once
// Private to src/sim: the OSMesa renderer's scene, rearranged for drawing
// (no OpenGL here). Triangles are grouped by material and, within one,
// ordered along a Morton curve so that consecutive triangles lie close
// together; fixed-size chunks of them carry bounding boxes for frustum culling.
//
// Every triangle gets a provoking vertex of its own (its first index) holding
// the triangle's draw index, which the fragment shader reads as a flat
// attribute to look up the instance id and the geometric normal. This is
// cheaper in llvmpipe than gl_PrimitiveID; vertices are duplicated where
// there are fewer vertices than triangles.
#include <cstdint>
#include <vector>

#include "stegnav/core/camera.hpp"
#include "stegnav/sim/scene_asset.hpp"

namespace stegnav::sim {

struct DrawChunk {
  std::uint32_t material = 0;        // index into the mesh's materials
  std::uint32_t first_triangle = 0;  // in draw order
  std::uint32_t triangle_count = 0;
  Box3f bounds;                      // of its triangles (world metres)
};

struct DrawMesh {
  std::vector<Vec3f> positions_m;              // per vertex
  std::vector<Vec2f> uvs;                      // per vertex; empty when the mesh has none
  std::vector<std::uint32_t> vertex_triangle;  // per vertex: the triangle it provokes (else 0)
  std::vector<std::uint32_t> indices;          // three per triangle, provoking vertex first
  std::vector<std::uint32_t> triangle_instance;  // per triangle in draw order, 0 = none
  std::vector<float> triangle_normal;          // per triangle: unit geometric normal x y z, 0
  std::vector<DrawChunk> chunks;               // in draw order, one material each

  size_t triangle_count() const { return triangle_instance.size(); }
};

// Throws stegnav::Error (naming the scene) for an inconsistent mesh.
DrawMesh make_draw_mesh(const SceneAsset& scene, std::uint32_t chunk_triangles = 2048);

// True when the box lies entirely outside the camera's view (behind the near
// plane at near_m or beyond a side of the image); conservative: false when in
// doubt.
bool outside_view(const Box3f& box, const Camera& camera, double near_m);

}  // namespace stegnav::sim
