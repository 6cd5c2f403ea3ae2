// stegnav geodesic: the walkable distance between two points of a scene.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "nav_options.hpp"
#include "stegnav/sim/geodesic.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kGeodesicHelp = R"(usage: stegnav geodesic --scene FILE --from x,y,z --to x,y,z [options]

Builds the scene's navigable grid and prints one JSON object:
  {"from_navigable": bool, "to_navigable": bool, "metres": number or null}
An end is navigable when a floor cell of the grid lies within 0.1 m of it
(horizontally) and 0.5 m of its height; y is the agent's feet. "metres" is the
shortest walkable path of the agent's centre (string-pulled over the grid,
see docs/navigation.md), null when an end is not navigable or the two are
not connected.

options:
  --scene FILE        render mesh (.glb .gltf .obj .ply)
  --from x,y,z        start, world metres (Habitat frame: y up)
  --to x,y,z          goal, world metres
)";

}  // namespace

int run_geodesic(const Arguments& arguments) {
  Args args("stegnav geodesic", arguments);
  if (args.flag("--help")) {
    std::printf("%s%s", kGeodesicHelp, kNavOptionsHelp);
    return 0;
  }
  const std::string scene_path = args.required("--scene");
  const Vec3f from = args.vec3("--from");
  const Vec3f to = args.vec3("--to");
  const sim::NavGridConfig config = read_nav_options(&args);
  args.finish();

  sim::SceneLoadOptions load;
  load.load_semantics = false;
  load.load_textures = false;
  const auto caster = std::make_shared<const sim::RayCaster>(sim::load_scene(scene_path, load));
  const sim::NavGrid grid = sim::NavGrid::build(*caster, config);
  sim::GeodesicPlanner planner(grid);

  const std::optional<double> metres = planner.distance(from, to);
  const nlohmann::json out = {{"from_navigable", planner.snap(from) != sim::kNoNavNode},
                              {"to_navigable", planner.snap(to) != sim::kNoNavNode},
                              {"metres", metres ? nlohmann::json(*metres) : nlohmann::json(nullptr)}};
  std::printf("%s\n", out.dump().c_str());
  return 0;
}

}  // namespace stegnav::cli
