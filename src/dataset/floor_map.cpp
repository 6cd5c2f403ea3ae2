#include "stegnav/dataset/floor_map.hpp"

#include <nlohmann/json.hpp>

#include "stegnav/core/config_fields.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/sim/navmesh.hpp"
#include "stegnav/sim/navmesh_raster.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace stegnav::dataset {
namespace {

constexpr double kMapCell_m = 0.05;

// the surface the run walked on: its config's navmesh section, else GOAT-Bench's
sim::NavMeshSettings settings_of(const nlohmann::json& navmesh_section) {
  const sim::NavMeshSettings goat = sim::goat_navmesh_settings();
  if (!navmesh_section.is_object()) return goat;
  try {
    sim::NavMeshSettings read = goat;
    read_config_fields(navmesh_section, "manifest.json: config", &read, "navmesh");
    read.validate();
    return read;
  } catch (const Error&) {
    return goat;
  }
}

}  // namespace

std::string floor_map_key(const std::string& mesh_path, const nlohmann::json& navmesh_section) {
  return cat(mesh_path, "|", config_to_json(settings_of(navmesh_section)).dump());
}

FloorMap load_floor_map(const std::string& mesh_path, const nlohmann::json& navmesh_section) {
  const sim::NavMeshSettings settings = settings_of(navmesh_section);
  sim::SceneLoadOptions options;
  options.load_textures = false;
  const sim::SceneAssetPtr asset = sim::load_scene(mesh_path, options);
  const std::shared_ptr<const sim::NavMesh> navmesh =
      sim::navmesh_for_scene(asset->mesh, mesh_path, asset->name, settings, sim::NavMeshSource::automatic).navmesh;
  const sim::NavMeshRaster raster(*navmesh, sim::NavLattice::covering(navmesh->bounds_m(), kMapCell_m));
  FloorMap map;
  map.origin_x_m = raster.lattice().origin_xz_m.x();
  map.origin_z_m = raster.lattice().origin_xz_m.y();
  map.cell_m = raster.lattice().spacing_m;
  raster.for_each([&](int i, int j, const sim::NavSample& s) { map.cells.push_back({i, j, s.y_m}); });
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
