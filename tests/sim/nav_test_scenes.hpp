#pragma once
// Scenes for the navigation tests: meshes built in code, written as .glb and
// loaded back with the scene loader, as the harness loads real scenes.
#include <memory>
#include <string>

#include "stegnav/scene/glb_writer.hpp"
#include "stegnav/sim/nav_grid.hpp"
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

inline std::shared_ptr<const NavGrid> grid_for(const TriangleMesh& mesh, const std::string& name,
                                               const NavGridConfig& config = {}) {
  const RayCasterPtr caster = load_via_glb(mesh, name);
  return std::make_shared<const NavGrid>(NavGrid::build(*caster, config));
}

// make_room without a ceiling, shifted by `offset_m`.
inline TriangleMesh open_room(float width_x_m, float depth_z_m, const Vec3f& offset_m = Vec3f::Zero()) {
  TriangleMesh mesh = test::make_room(width_x_m, depth_z_m, 2.5f, 0.1f, test::Ceiling::none);
  for (Vec3f& p : mesh.positions_m) p += offset_m;
  return mesh;
}

inline Vec3f at(float x, float y, float z) { return Vec3f(x, y, z); }

// A room split at x = 0 by a zero-thickness wall (one quad, visible from both
// sides to rays) from z = -2 to z = 0.8, leaving a doorway z in [0.8, 2].
inline TriangleMesh room_with_thin_wall() {
  TriangleMesh mesh = open_room(6.0f, 4.0f);
  test::add_quad(&mesh, at(0, 0, -2), at(0, 0, 0.8f), at(0, 2.5f, 0.8f), at(0, 2.5f, -2), test::kRoomWallMaterial);
  return mesh;
}

}  // namespace stegnav::sim::nav_test
