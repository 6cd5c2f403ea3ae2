// stegnav geodesic: the walkable distance between two points of a scene.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "nav_options.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kGeodesicHelp = R"(usage: stegnav geodesic --scene FILE --from x,y,z --to x,y,z [options]

Prints the geodesic distance between two points as Habitat computes it, on
the scene's navmesh (docs/navigation.md), as one JSON object:
  {"from_navigable": bool, "to_navigable": bool, "metres": number or null,
   "navmesh": "baked" or the .navmesh file read}
An end is navigable when it lies within 1 cm (horizontally) and 0.5 m (in
height) of the navmesh (habitat-sim's isNavigable); y is the agent's feet.
"metres" is Detour's straight path between the ends snapped to the navmesh
(findPath + findStraightPath, its 3D segment lengths summed), null when an
end snaps to no polygon within (2, 4, 2) m or the two are not connected.

options:
  --scene FILE        render mesh (.glb .gltf .obj .ply)
  --from x,y,z        start, world metres (Habitat frame: y up)
  --to x,y,z          goal, world metres
)";

}  // namespace

int run_geodesic(const Arguments& arguments) {
  Args args("stegnav geodesic", arguments);
  if (args.flag("--help")) {
    std::printf("%s%s%s", kGeodesicHelp, kUpOptionHelp, kNavMeshOptionsHelp);
    return 0;
  }
  const std::string scene_path = args.required("--scene");
  const Vec3f from = args.vec3("--from");
  const Vec3f to = args.vec3("--to");
  const NavMeshOptions options = read_navmesh_options(&args);
  args.finish();

  const sim::SceneNavMesh navmesh = load_nav_scene(scene_path, options).navmesh;
  sim::NavMeshQuery query(navmesh.navmesh);

  const std::optional<double> metres = query.distance(from, to);
  const nlohmann::json out = {{"from_navigable", query.is_navigable(from)},
                              {"to_navigable", query.is_navigable(to)},
                              {"metres", metres ? nlohmann::json(*metres) : nlohmann::json(nullptr)},
                              {"navmesh", navmesh.file.empty() ? std::string("baked") : navmesh.file}};
  std::printf("%s\n", out.dump().c_str());
  return 0;
}

}  // namespace stegnav::cli
