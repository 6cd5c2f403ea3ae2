#pragma once
// Scenes for the navigation tests: meshes built in code, written as .glb and
// loaded back with the scene loader, as the harness loads real scenes, and
// their navmeshes baked as the harness bakes them.
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "stegnav/scene/glb_writer.hpp"
#include "stegnav/sim/navmesh.hpp"
#include "stegnav/sim/navmesh_raster.hpp"
#include "stegnav/sim/ray_caster.hpp"
#include "stegnav/sim/scene_loader.hpp"
#include "support/mesh_builders.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::sim::nav_test {

inline RayCasterPtr load_via_glb(const TriangleMesh& mesh, const std::string& name) {
  const test::TempDir dir("stegnav-nav");
  const std::string path = dir.path(name + ".glb");
  scene::write_glb(path, mesh);
  SceneLoadOptions options;
  options.load_semantics = false;
  return std::make_shared<const RayCaster>(load_scene(path, options));
}

// The navmesh of the scene as loaded (habitat-sim's settings unless given).
inline std::shared_ptr<const NavMesh> navmesh_of(const RayCaster& caster, const NavMeshSettings& settings = {}) {
  return NavMesh::bake(caster.scene().mesh, settings, caster.scene().name);
}

inline std::shared_ptr<const NavMesh> navmesh_for(const TriangleMesh& mesh, const std::string& name,
                                                  const NavMeshSettings& settings = {}) {
  return navmesh_of(*load_via_glb(mesh, name), settings);
}

// Points of the navmesh's largest island (a 5 cm lattice, row by row), taken
// greedily when at least spacing_m from every point taken; at most max_count.
inline std::vector<Vec3f> spread_points(const NavMesh& navmesh, float spacing_m,
                                        size_t max_count = std::numeric_limits<size_t>::max()) {
  const NavMeshRaster raster(navmesh, NavLattice::covering(navmesh.bounds_m(), 0.05));
  std::vector<Vec3f> out;
  raster.for_each([&](int i, int j, const NavSample& sample) {
    if (sample.island != 0 || out.size() >= max_count) return;
    const Vec3f p = raster.position_m(i, j, sample);
    for (const Vec3f& q : out) {
      if ((p - q).norm() < spacing_m) return;
    }
    out.push_back(p);
  });
  return out;
}

// make_room without a ceiling, shifted by `offset_m`.
inline TriangleMesh open_room(float width_x_m, float depth_z_m, const Vec3f& offset_m = Vec3f::Zero()) {
  TriangleMesh mesh = test::make_room(width_x_m, depth_z_m, 2.5f, 0.1f, test::Ceiling::none);
  for (Vec3f& p : mesh.positions_m) p += offset_m;
  return mesh;
}

inline Vec3f at(float x, float y, float z) { return Vec3f(x, y, z); }

// Two storeys 2.7 m apart joined by 18 stairs (0.15 m rise, 0.3 m tread):
// the ground floor x in [0, 12], z in [0, 4]; the upper floor, a 0.2 m slab,
// over x in [0, 3] (its top at y = 2.7, 2.5 m of headroom under it); the
// stairs in z in [0, 1.2] climb from x = 8.4 (bottom) to x = 3 (top), each a
// solid block down to the floor. A 1 m cube stands on the ground floor at
// x in [10, 11], z in [2.5, 3.5]. No walls: the navmesh ends at the edges.
constexpr float kStoreyHeight_m = 2.7f;
constexpr float kStairTop_x_m = 3.0f;
constexpr float kStairBottom_x_m = 3.0f + 18 * 0.3f;  // 8.4
constexpr float kStairWidth_m = 1.2f;

inline TriangleMesh two_storeys() {
  TriangleMesh mesh;
  const std::uint32_t m = test::add_material(&mesh, "concrete", Vec3f(0.6f, 0.6f, 0.6f));
  test::add_box(&mesh, Vec3f(0, -0.1f, 0), Vec3f(12, 0, 4), m);
  test::add_box(&mesh, Vec3f(0, kStoreyHeight_m - 0.2f, 0), Vec3f(kStairTop_x_m, kStoreyHeight_m, 4), m);
  for (int i = 0; i < 18; ++i) {
    const float x1 = kStairBottom_x_m - 0.3f * static_cast<float>(i);
    test::add_box(&mesh, Vec3f(x1 - 0.3f, 0, 0), Vec3f(x1, 0.15f * static_cast<float>(i + 1), kStairWidth_m), m);
  }
  test::add_box(&mesh, Vec3f(10, 0, 2.5f), Vec3f(11, 1, 3.5f), m);
  return mesh;
}

}  // namespace stegnav::sim::nav_test
