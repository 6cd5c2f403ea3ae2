#pragma once
// Writing a generated house in HM3D's layout, so that the simulator loads it
// exactly as it loads HM3D (sim::load_scene):
//   <root>/scenes/<split>/<NNNNN-name>/<name>.glb             render mesh, textures embedded
//   <root>/scenes/<split>/<NNNNN-name>/<name>.semantic.glb    the same triangles, painted by instance
//   <root>/scenes/<split>/<NNNNN-name>/<name>.semantic.txt    id, colour, category, region
//   <root>/scenes/<split>/<NNNNN-name>/<name>.scene_info.json rooms, doors, objects (scene_info.hpp)
// where the scene is "NNNNN-name" (e.g. "00000-TEEsavRa"). The same house
// always gives byte-identical files.
#include <string>

#include "stegnav/core/mesh.hpp"
#include "stegnav/scene/house_mesh.hpp"
#include "stegnav/scene/scene_info.hpp"

namespace stegnav::scene {

struct Hm3dScenePaths {
  std::string dir;            // <root>/scenes/<split>/<NNNNN-name>
  std::string glb;            // the render mesh: what sim::load_scene takes
  std::string semantic_glb;
  std::string semantic_txt;
  std::string scene_info;
};

// Throws stegnav::Error unless scene_name is "<digits>-<name>" with a
// non-empty name of letters and digits, and split is a plain folder name.
Hm3dScenePaths hm3d_scene_paths(const std::string& root, const std::string& split, const std::string& scene_name);

// The semantic mesh: the render mesh's triangles in order with its materials
// (textures and UVs dropped), every triangle with three vertices of its own
// coloured (COLOR_0) with its instance's colour; instance 0 would be black.
TriangleMesh make_semantic_mesh(const HouseMesh& house);

// Writes the four files, creating the folders; throws stegnav::Error naming a
// file that cannot be written.
Hm3dScenePaths write_hm3d_scene(const std::string& root, const std::string& split, const std::string& scene_name,
                                const HouseMesh& house, const SceneInfo& info);

}  // namespace stegnav::scene
