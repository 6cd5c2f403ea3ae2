// stegnav navmesh: a scene's navmesh, baked with Recast or read from the
// habitat-sim file beside it; a JSON summary, and habitat-sim's file written.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "nav_options.hpp"
#include "stegnav/core/config_fields.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kNavmeshHelp = R"(usage: stegnav navmesh --scene FILE [--out FILE.navmesh] [options]

Bakes the scene's navmesh with Recast in habitat-sim's steps and settings
(docs/navigation.md), or reads the .navmesh beside the mesh, and prints a
JSON summary: where it came from, the seconds it took, its polygons, its
islands (largest first) with their areas, the navigable area and the
settings. --out writes it as a habitat-sim .navmesh file (version 2, the
settings included), which habitat-sim's PathFinder.load_nav_mesh reads.

options:
  --scene FILE        render mesh (.glb .gltf .obj .ply)
  --out FILE          the .navmesh file to write
)";

}  // namespace

int run_navmesh(const Arguments& arguments) {
  Args args("stegnav navmesh", arguments);
  if (args.flag("--help")) {
    std::printf("%s%s%s", kNavmeshHelp, kUpOptionHelp, kNavMeshOptionsHelp);
    return 0;
  }
  const std::string scene_path = args.required("--scene");
  const std::optional<std::string> out_path = args.value("--out");
  const NavMeshOptions options = read_navmesh_options(&args);
  args.finish();

  const NavScene loaded = load_nav_scene(scene_path, options);
  const sim::SceneAssetPtr& scene = loaded.scene;
  const sim::SceneNavMesh& made = loaded.navmesh;
  if (out_path) made.navmesh->save(*out_path);

  nlohmann::json islands = nlohmann::json::array();
  for (const sim::NavIsland& island : made.navmesh->islands()) {
    islands.push_back({{"area_m2", island.area_m2},
                       {"min", {island.bounds_m.min_m.x(), island.bounds_m.min_m.y(), island.bounds_m.min_m.z()}},
                       {"max", {island.bounds_m.max_m.x(), island.bounds_m.max_m.y(), island.bounds_m.max_m.z()}}});
  }
  const nlohmann::json out = {{"scene", scene->name},
                              {"navmesh", made.file.empty() ? std::string("baked") : made.file},
                              {"seconds", made.seconds},
                              {"triangles", scene->mesh.triangle_count()},
                              {"polygons", made.navmesh->polygon_count()},
                              {"navigable_area_m2", made.navmesh->navigable_area_m2()},
                              {"islands", islands},
                              {"settings", config_to_json(made.navmesh->settings())},
                              {"written", out_path ? nlohmann::json(*out_path) : nlohmann::json(nullptr)}};
  std::printf("%s\n", out.dump(2).c_str());
  return 0;
}

}  // namespace stegnav::cli
