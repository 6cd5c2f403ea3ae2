// HM3D-format scenes: the render mesh plus, when present, the semantic pair.
#include "stegnav/sim/scene_loader.hpp"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "instance_transfer.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"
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

std::optional<std::string> stage_config_beside(const std::string& mesh_path) {
  const std::string path = scene_stem(mesh_path) + ".stage_config.json";
  if (!exists(path)) return std::nullopt;
  return path;
}

UpAxis stage_config_up(const std::string& stage_config_path) {
  const nlohmann::json config = read_json_file(stage_config_path);
  const auto vector_of = [&](const char* key) -> std::optional<Vec3f> {
    if (!config.is_object() || !config.contains(key)) return std::nullopt;
    const nlohmann::json& v = config.at(key);
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number()) {
      throw Error(cat(stage_config_path, ": ", key, ": expected three numbers, got ", v.dump()));
    }
    return Vec3f(v[0].get<float>(), v[1].get<float>(), v[2].get<float>());
  };
  const std::optional<Vec3f> up = vector_of("up");
  const std::optional<Vec3f> front = vector_of("front");
  const auto is = [](const std::optional<Vec3f>& v, const Vec3f& w) { return v && (*v - w).norm() < 1e-4f; };
  if (!up || is(up, Vec3f(0, 1, 0))) {
    if (!front || is(front, Vec3f(0, 0, -1))) return UpAxis::y;
  } else if (is(up, Vec3f(0, 0, 1))) {
    if (!front || is(front, Vec3f(0, 1, 0))) return UpAxis::z;
  }
  const auto text = [](const std::optional<Vec3f>& v) {
    return v ? cat("(", v->x(), ", ", v->y(), ", ", v->z(), ")") : std::string("absent");
  };
  throw Error(cat(stage_config_path, ": up ", text(up), ", front ", text(front),
                  ": only y-up (up (0, 1, 0), front (0, 0, -1)) and z-up (up (0, 0, 1), front (0, 1, 0)) stages are read"));
}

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
  UpAxis up = options.up;
  if (up == UpAxis::stage_config) {
    const std::optional<std::string> stage = stage_config_beside(path);
    up = stage ? stage_config_up(*stage) : UpAxis::y;
  }
  if (up == UpAxis::z) {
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
