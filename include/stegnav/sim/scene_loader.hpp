#pragma once
// Loading meshes and HM3D-format scenes with assimp.
//
// A scene path names the render mesh (`<name>.glb`, also .gltf, .obj, .ply).
// When `<name>.semantic.txt` and `<name>.semantic.glb` sit beside it, every
// render triangle gets the instance id whose colour the semantic mesh paints
// there (COLOR_0 vertex colours looked up in semantic.txt).
#include <string>

#include "stegnav/core/mesh.hpp"
#include "stegnav/sim/scene_asset.hpp"

namespace stegnav::sim {

struct SceneLoadOptions {
  bool load_semantics = true;  // look for <name>.semantic.{txt,glb} beside the mesh
  bool load_textures = true;   // decode diffuse / base-colour textures
  // The file's up axis is +z (habitat-sim's rule for MP3D-style meshes such
  // as its own simple_room.glb): turned into the y-up world frame as
  // habitat-sim does, world (x, y, z) = (x_f, z_f, -y_f).
  bool z_up = false;
};

// Loads any assimp-readable triangle mesh (node transforms applied, so vertex
// positions are in world coordinates). Throws stegnav::Error naming the file
// for a missing file, an unsupported format or a corrupt mesh.
TriangleMesh load_mesh(const std::string& path, bool load_textures = true);

SceneAssetPtr load_scene(const std::string& path, const SceneLoadOptions& options = {});

// A scene built in memory (the generator checks what it made before writing
// it); throws stegnav::Error when the mesh or the instances are inconsistent.
SceneAssetPtr make_scene_asset(std::string name, TriangleMesh mesh, std::vector<std::uint32_t> triangle_instance,
                               SemanticAnnotations semantics);

// Paths of the semantic files for a render mesh path: "a/b.glb" ->
// "a/b.semantic.glb" and "a/b.semantic.txt". A ".basis" infix (HM3D's
// "b.basis.glb") is dropped.
std::string semantic_mesh_path(const std::string& mesh_path);
std::string semantic_txt_path(const std::string& mesh_path);

}  // namespace stegnav::sim
