#include "support/scene_files.hpp"

#include <filesystem>
#include <system_error>

#include "stegnav/core/error.hpp"
#include "stegnav/scene/glb_writer.hpp"

namespace stegnav::test {

const scene::FurnitureCatalog& primitive_catalog() {
  static const scene::FurnitureCatalog catalog = scene::make_primitive_catalog();
  return catalog;
}
namespace {

Vec3f color_of(std::uint32_t rgb) {
  return Vec3f(static_cast<float>((rgb >> 16) & 0xFF), static_cast<float>((rgb >> 8) & 0xFF),
               static_cast<float>(rgb & 0xFF)) / 255.0f;
}

// Colour of an instance: its annotation's, black for 0.
std::uint32_t instance_color(std::uint32_t instance, const sim::SemanticAnnotations& annotations) {
  if (instance == 0) return 0;
  const sim::SemanticObject* object = annotations.find(instance);
  if (object == nullptr) throw Error(cat("semantic mesh: instance ", instance, " is not annotated"));
  return object->color_rgb;
}

}  // namespace

TriangleMesh make_semantic_mesh(const TriangleMesh& render_mesh,
                                const std::vector<std::uint32_t>& triangle_instance,
                                const sim::SemanticAnnotations& annotations) {
  render_mesh.validate("semantic mesh");
  if (triangle_instance.size() != render_mesh.triangle_count()) {
    throw Error(cat("semantic mesh: ", triangle_instance.size(), " instance ids for ",
                    render_mesh.triangle_count(), " triangles"));
  }
  for (const sim::SemanticObject& object : annotations.objects()) {
    if (object.color_rgb == 0) {
      throw Error(cat("semantic mesh: id ", object.id, " uses black, reserved for instance 0"));
    }
  }
  TriangleMesh semantic;
  semantic.materials = render_mesh.materials;
  for (Material& material : semantic.materials) material.texture = -1;
  semantic.triangle_material = render_mesh.triangle_material;
  // three unshared vertices a triangle, all of its instance's colour
  for (size_t t = 0; t < render_mesh.triangle_count(); ++t) {
    const Vec3f color = color_of(instance_color(triangle_instance[t], annotations));
    for (int corner = 0; corner < 3; ++corner) {
      semantic.indices.push_back(static_cast<std::uint32_t>(semantic.positions_m.size()));
      semantic.positions_m.push_back(render_mesh.positions_m[render_mesh.indices[3 * t + corner]]);
      semantic.colors.push_back(color);
    }
  }
  return semantic;
}

std::string write_hm3d_scene(const std::string& dir, const std::string& name,
                             const TriangleMesh& render_mesh,
                             const std::vector<std::uint32_t>& triangle_instance,
                             const sim::SemanticAnnotations& annotations) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw Error(cat(dir, ": cannot create directory: ", error.message()));
  const TriangleMesh semantic = make_semantic_mesh(render_mesh, triangle_instance, annotations);
  const std::string base = dir + "/" + name;
  scene::write_glb(base + ".glb", render_mesh);
  scene::GlbWriteOptions semantic_options;
  semantic_options.write_textures = false;
  scene::write_glb(base + ".semantic.glb", semantic, semantic_options);
  sim::write_semantic_txt(base + ".semantic.txt", annotations);
  return base + ".glb";
}

sim::SemanticAnnotations make_annotations(const std::vector<std::string>& categories) {
  std::vector<sim::SemanticObject> objects;
  for (size_t i = 0; i < categories.size(); ++i) {
    sim::SemanticObject object;
    object.id = static_cast<std::uint32_t>(i + 1);
    // an odd multiplier is a bijection mod 2^24: distinct and never black for ids < 2^24
    object.color_rgb = (object.id * 0x9E3779u) & 0xFFFFFFu;
    object.category = categories[i];
    objects.push_back(object);
  }
  return sim::SemanticAnnotations(std::move(objects));
}

std::vector<std::uint32_t> instances_by_material(const TriangleMesh& mesh,
                                                 const std::vector<std::uint32_t>& instance_of_material) {
  std::vector<std::uint32_t> instances;
  instances.reserve(mesh.triangle_count());
  for (std::uint32_t material : mesh.triangle_material) {
    instances.push_back(material < instance_of_material.size() ? instance_of_material[material] : 0u);
  }
  return instances;
}

}  // namespace stegnav::test
