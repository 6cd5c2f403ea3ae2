#include "stegnav/scene/hm3d_writer.hpp"

#include <cctype>
#include <filesystem>
#include <future>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/scene/glb_writer.hpp"
#include "stegnav/sim/semantic_txt.hpp"

namespace stegnav::scene {
namespace {

bool all_of(const std::string& text, int (*is)(int)) {
  for (char c : text) {
    if (!is(static_cast<unsigned char>(c))) return false;
  }
  return !text.empty();
}

Vec3f rgb_of(std::uint32_t color) {
  return Vec3f(static_cast<float>((color >> 16) & 0xFF), static_cast<float>((color >> 8) & 0xFF),
               static_cast<float>(color & 0xFF)) / 255.0f;
}

}  // namespace

Hm3dScenePaths hm3d_scene_paths(const std::string& root, const std::string& split, const std::string& scene_name) {
  const size_t dash = scene_name.find('-');
  const std::string number = dash == std::string::npos ? "" : scene_name.substr(0, dash);
  const std::string name = dash == std::string::npos ? "" : scene_name.substr(dash + 1);
  if (!all_of(number, std::isdigit) || !all_of(name, std::isalnum)) {
    throw Error(cat("scene name '", scene_name, "': must be <digits>-<letters and digits>, e.g. 00800-TEEsavR23oF"));
  }
  if (split.empty() || split.find('/') != std::string::npos || split == "." || split == "..") {
    throw Error(cat("split '", split, "': must be a plain folder name, e.g. train or val"));
  }
  Hm3dScenePaths paths;
  paths.dir = (std::filesystem::path(root) / "scenes" / split / scene_name).string();
  const std::string base = paths.dir + "/" + name;
  paths.glb = base + ".glb";
  paths.semantic_glb = base + ".semantic.glb";
  paths.semantic_txt = base + ".semantic.txt";
  paths.scene_info = base + ".scene_info.json";
  return paths;
}

TriangleMesh make_semantic_mesh(const HouseMesh& house) {
  const TriangleMesh& render = house.mesh;
  STEGNAV_CHECK(house.triangle_instance.size() == render.triangle_count(), "one instance per triangle");
  TriangleMesh semantic;
  semantic.materials = render.materials;
  for (Material& material : semantic.materials) material.texture = -1;
  semantic.triangle_material = render.triangle_material;
  semantic.positions_m.reserve(3 * render.triangle_count());
  semantic.colors.reserve(3 * render.triangle_count());
  semantic.indices.reserve(3 * render.triangle_count());
  for (size_t t = 0; t < render.triangle_count(); ++t) {
    const std::uint32_t id = house.triangle_instance[t];
    const sim::SemanticObject* object = id == 0 ? nullptr : house.semantics.find(id);
    STEGNAV_CHECK(id == 0 || object != nullptr, cat("instance ", id, " is annotated"));
    const Vec3f color = object == nullptr ? Vec3f::Zero().eval() : rgb_of(object->color_rgb);
    for (int corner = 0; corner < 3; ++corner) {
      semantic.indices.push_back(static_cast<std::uint32_t>(semantic.positions_m.size()));
      semantic.positions_m.push_back(render.positions_m[render.indices[3 * t + corner]]);
      semantic.colors.push_back(color);
    }
  }
  return semantic;
}

Hm3dScenePaths write_hm3d_scene(const std::string& root, const std::string& split, const std::string& scene_name,
                                const HouseMesh& house, const SceneInfo& info) {
  const Hm3dScenePaths paths = hm3d_scene_paths(root, split, scene_name);
  std::error_code error;
  std::filesystem::create_directories(paths.dir, error);
  if (error) throw Error(cat(paths.dir, ": cannot create folder: ", error.message()));

  // the two meshes are encoded in parallel (each file's bytes do not depend on it)
  auto semantic = std::async(std::launch::async, [&] {
    GlbWriteOptions semantic_options;
    semantic_options.write_textures = false;
    write_glb(paths.semantic_glb, make_semantic_mesh(house), semantic_options);
  });
  GlbWriteOptions render_options;
  render_options.write_vertex_colors = false;
  try {
    write_glb(paths.glb, house.mesh, render_options);
  } catch (...) {
    semantic.wait();
    throw;
  }
  semantic.get();  // rethrows a failure of the semantic mesh
  sim::write_semantic_txt(paths.semantic_txt, house.semantics);
  write_scene_info(paths.scene_info, info);
  return paths;
}

}  // namespace stegnav::scene
