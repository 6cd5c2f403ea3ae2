#include "stegnav/dataset/floor_map.hpp"

#include <nlohmann/json.hpp>

#include "stegnav/core/config_fields.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/sim/nav_grid.hpp"
#include "stegnav/sim/ray_caster.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace stegnav::dataset {
namespace {

// the surface the run walked on: its config's nav section, else GOAT's body
sim::NavGridConfig nav_config_of(const nlohmann::json& nav_section) {
  sim::NavGridConfig nav;
  nav.agent_radius_m = 0.17;
  if (!nav_section.is_object()) return nav;
  try {
    sim::NavGridConfig read;
    read_config_fields(nav_section, "manifest.json: config", &read, "nav");
    read.validate();
    return read;
  } catch (const Error&) {
    return nav;
  }
}

}  // namespace

std::string floor_map_key(const std::string& mesh_path, const nlohmann::json& nav_section) {
  return cat(mesh_path, "|", config_to_json(nav_config_of(nav_section)).dump());
}

FloorMap load_floor_map(const std::string& mesh_path, const nlohmann::json& nav_section) {
  const sim::NavGridConfig nav = nav_config_of(nav_section);
  sim::SceneLoadOptions options;
  options.load_textures = false;
  const sim::SceneAssetPtr asset = sim::load_scene(mesh_path, options);
  const sim::RayCaster caster(asset);
  const sim::NavGrid grid = sim::NavGrid::build(caster, nav);
  FloorMap map;
  map.origin_x_m = grid.origin_xz_m().x();
  map.origin_z_m = grid.origin_xz_m().y();
  map.cell_m = grid.config().cell_size_m;
  for (int z = 0; z < grid.columns_z(); ++z) {
    for (int x = 0; x < grid.columns_x(); ++x) {
      const auto [first, last] = grid.column_nodes(x, z);
      for (sim::NavNodeId n = first; n < last; ++n) map.cells.push_back({x, z, grid.floor_height_m(n)});
    }
  }
  // instance boxes from the render triangles
  const TriangleMesh& mesh = asset->mesh;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t id = asset->instance_of_triangle(t);
    if (id == 0) continue;
    Box3f& box = map.object_boxes[id];
    for (size_t k = 0; k < 3; ++k) box.extend(mesh.positions_m[mesh.indices[3 * t + k]]);
  }
  return map;
}

}  // namespace stegnav::dataset
