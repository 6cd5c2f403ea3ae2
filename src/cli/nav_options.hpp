#pragma once
// The navigation options of `stegnav geodesic`, `stegnav navmesh` and
// `stegnav navgrid`.
#include <string>

#include "args.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/sim/navmesh.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace stegnav::cli {

constexpr const char* kNavMeshOptionsHelp =
    "navmesh (habitat-sim's NavMeshSettings defaults):\n"
    "  --bake              bake from the mesh even when a .navmesh lies beside it\n"
    "                      (NAME.basis.navmesh or NAME.navmesh, used as it is when it was\n"
    "                      baked with the settings below, else baked again with a warning)\n"
    "  --agent-radius M    agent radius in metres (default 0.1)\n"
    "  --agent-height M    agent height in metres (default 1.5)\n"
    "  --max-climb M       highest step in metres (default 0.2)\n"
    "  --max-slope DEG     steepest walkable slope in degrees (default 45)\n"
    "  --cell-size M       Recast cell size in metres (default 0.05)\n"
    "  --cell-height M     Recast cell height in metres (default 0.2)\n";

constexpr const char* kUpOptionHelp =
    "  --up y|z            the mesh file's up axis (default: the \"up\" of NAME.stage_config.json\n"
    "                      beside the mesh, habitat-sim's stage config, else y; z turns it y-up\n"
    "                      as habitat-sim does)\n";

// --up y|z; absent: the stage config's.
inline sim::UpAxis read_up_option(Args* args) {
  const std::optional<std::string> up = args->value("--up");
  if (!up) return sim::UpAxis::stage_config;
  if (*up != "y" && *up != "z") throw Error(cat("--up = ", *up, ": must be y or z"));
  return *up == "z" ? sim::UpAxis::z : sim::UpAxis::y;
}

struct NavMeshOptions {
  sim::NavMeshSettings settings;
  sim::NavMeshSource source = sim::NavMeshSource::automatic;
  sim::UpAxis up = sim::UpAxis::stage_config;  // --up
};

// Reads the options above into validated settings.
inline NavMeshOptions read_navmesh_options(Args* args) {
  NavMeshOptions o;
  o.source = args->flag("--bake") ? sim::NavMeshSource::bake : sim::NavMeshSource::automatic;
  sim::NavMeshSettings& s = o.settings;
  s.agent_radius_m = args->number("--agent-radius", s.agent_radius_m);
  s.agent_height_m = args->number("--agent-height", s.agent_height_m);
  s.agent_max_climb_m = args->number("--max-climb", s.agent_max_climb_m);
  s.agent_max_slope_deg = args->number("--max-slope", s.agent_max_slope_deg);
  s.cell_size_m = args->number("--cell-size", s.cell_size_m);
  s.cell_height_m = args->number("--cell-height", s.cell_height_m);
  s.validate();
  o.up = read_up_option(args);
  return o;
}

// A scene's mesh (no semantics, no textures), y up, and its navmesh.
struct NavScene {
  sim::SceneAssetPtr scene;
  sim::SceneNavMesh navmesh;
};

inline NavScene load_nav_scene(const std::string& path, const NavMeshOptions& options) {
  sim::SceneLoadOptions load;
  load.load_semantics = false;
  load.load_textures = false;
  load.up = options.up;
  NavScene out;
  out.scene = sim::load_scene(path, load);
  out.navmesh = sim::navmesh_for_scene(out.scene->mesh, out.scene->mesh_path, out.scene->name, options.settings,
                                       options.source);
  return out;
}

}  // namespace stegnav::cli
