// HM3D-format scenes: the render mesh plus, when present, the semantic pair.
#include "stegnav/sim/scene_loader.hpp"

#include <filesystem>

#include "instance_transfer.hpp"
#include "stegnav/core/log.hpp"

namespace stegnav::sim {
namespace {

namespace fs = std::filesystem;

// "a/b.basis.glb" -> "a/b"; "a/b.glb" -> "a/b".
std::string scene_stem(const std::string& mesh_path) {
  fs::path path(mesh_path);
  std::string stem = path.stem().string();
  const std::string basis = ".basis";
  if (stem.size() > basis.size() && stem.compare(stem.size() - basis.size(), basis.size(), basis) == 0) {
    stem.resize(stem.size() - basis.size());
  }
  return (path.parent_path() / stem).string();
}

bool exists(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

}  // namespace

std::string semantic_mesh_path(const std::string& mesh_path) { return scene_stem(mesh_path) + ".semantic.glb"; }
std::string semantic_txt_path(const std::string& mesh_path) { return scene_stem(mesh_path) + ".semantic.txt"; }

SceneAssetPtr load_scene(const std::string& path, const SceneLoadOptions& options) {
  auto asset = std::make_shared<SceneAsset>();
  asset->mesh_path = path;
  asset->name = fs::path(scene_stem(path)).filename().string();
  asset->mesh = load_mesh(path, options.load_textures);
  asset->bounds = asset->mesh.bounds();

  if (options.load_semantics) {
    const std::string txt = semantic_txt_path(path);
    const std::string glb = semantic_mesh_path(path);
    const bool have_txt = exists(txt);
    const bool have_glb = exists(glb);
    if (have_txt != have_glb) {
      throw Error(cat(path, ": semantic annotations are incomplete: found ", have_txt ? txt : glb,
                      " but not ", have_txt ? glb : txt));
    }
    if (have_txt) {
      asset->semantics = sim::read_semantic_txt(txt);
      const TriangleMesh semantic_mesh = load_mesh(glb, /*load_textures=*/false);
      if (semantic_mesh.colors.empty()) throw Error(cat(glb, ": semantic mesh has no vertex colours (COLOR_0)"));
      const auto semantic_ids = semantic_triangle_ids(semantic_mesh, asset->semantics);
      asset->triangle_instance = transfer_instances(asset->mesh, semantic_mesh, semantic_ids);
    }
  }
  if (options.z_up) {
    // a proper rotation (determinant 1): windings and so up-facing floors are kept
    for (Vec3f& p : asset->mesh.positions_m) p = Vec3f(p.x(), p.z(), -p.y());
    asset->bounds = asset->mesh.bounds();
  }
  log_debug(path, ": ", asset->mesh.triangle_count(), " triangles, ", asset->semantics.objects().size(),
            " annotated objects");
  return asset;
}

SceneAssetPtr make_scene_asset(std::string name, TriangleMesh mesh, std::vector<std::uint32_t> triangle_instance,
                               SemanticAnnotations semantics) {
  mesh.validate(name);
  if (!triangle_instance.empty() && triangle_instance.size() != mesh.triangle_count()) {
    throw Error(cat(name, ": ", triangle_instance.size(), " triangle instances for ", mesh.triangle_count(),
                    " triangles"));
  }
  for (std::uint32_t id : triangle_instance) {
    if (id != 0 && semantics.find(id) == nullptr) throw Error(cat(name, ": instance ", id, " is not annotated"));
  }
  auto asset = std::make_shared<SceneAsset>();
  asset->name = std::move(name);
  asset->mesh_path = asset->name;
  asset->mesh = std::move(mesh);
  asset->bounds = asset->mesh.bounds();
  asset->triangle_instance = std::move(triangle_instance);
  asset->semantics = std::move(semantics);
  return asset;
}

}  // namespace stegnav::sim
