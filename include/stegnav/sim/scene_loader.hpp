#pragma once
// Loading meshes and HM3D-format scenes with assimp.
//
// A scene path names the render mesh (`<name>.glb`, also .gltf, .obj, .ply).
// When `<name>.semantic.txt` and `<name>.semantic.glb` sit beside it, every
// render triangle gets the instance id whose colour the semantic mesh paints
// there (COLOR_0 vertex colours looked up in semantic.txt).
#include <optional>
#include <string>

#include "stegnav/core/mesh.hpp"
#include "stegnav/sim/scene_asset.hpp"

namespace stegnav::sim {

// The up axis of a mesh file. A z-up file (MP3D-style meshes such as
// habitat-sim's own simple_room.glb) is turned into the y-up world frame as
// habitat-sim turns it, world (x, y, z) = (x_f, z_f, -y_f).
enum class UpAxis {
  stage_config,  // habitat-sim's stage config beside the mesh says (stage_config_up); y without one
  y,
  z,
};

struct SceneLoadOptions {
  bool load_semantics = true;  // look for <name>.semantic.{txt,glb} beside the mesh
  bool load_textures = true;   // decode diffuse / base-colour textures
  UpAxis up = UpAxis::stage_config;
};

// habitat-sim's stage config of a mesh, <dir>/<NAME>.stage_config.json (NAME
// as for the semantic files), when it exists.
std::optional<std::string> stage_config_beside(const std::string& mesh_path);
// The up axis its "up" (and "front") give: y for up (0, 1, 0) (front
// (0, 0, -1) or absent), z for up (0, 0, 1) (front (0, 1, 0) or absent), y
// when the file has no "up". Throws stegnav::Error naming the file for
// unreadable JSON or another frame.
UpAxis stage_config_up(const std::string& stage_config_path);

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
