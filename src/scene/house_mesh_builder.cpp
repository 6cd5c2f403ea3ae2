#include "house_mesh_builder.hpp"

#include <cmath>

#include "stegnav/core/error.hpp"

namespace stegnav::scene {
namespace {

// cos and sin of a yaw, exact for multiples of 90 degrees (so that turned
// models land on round coordinates and files do not depend on libm's last bit).
void yaw_cos_sin(float yaw_deg, float* c, float* s) {
  const double quarter = yaw_deg / 90.0;
  if (std::fabs(quarter - std::round(quarter)) < 1e-9) {
    static const float kCos[4] = {1, 0, -1, 0}, kSin[4] = {0, 1, 0, -1};
    const int k = static_cast<int>(((std::lround(quarter) % 4) + 4) % 4);
    *c = kCos[k];
    *s = kSin[k];
    return;
  }
  const double yaw = deg_to_rad(yaw_deg);
  *c = static_cast<float>(std::cos(yaw));
  *s = static_cast<float>(std::sin(yaw));
}

}  // namespace

std::uint32_t HouseMeshBuilder::material(const std::string& name, const Vec3f& base_color) {
  const auto it = material_by_name_.find(name);
  if (it != material_by_name_.end()) return it->second;
  const auto index = static_cast<std::uint32_t>(mesh_.materials.size());
  Material material;
  material.name = name;
  material.base_color = base_color;
  mesh_.materials.push_back(material);
  material_by_name_.emplace(name, index);
  return index;
}

std::uint32_t HouseMeshBuilder::add_vertex(const Vec3f& p_m, const Vec2f& uv) {
  mesh_.positions_m.push_back(p_m);
  mesh_.uvs.push_back(uv);
  return static_cast<std::uint32_t>(mesh_.positions_m.size() - 1);
}

void HouseMeshBuilder::add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t material,
                                    std::uint32_t instance) {
  mesh_.indices.insert(mesh_.indices.end(), {a, b, c});
  mesh_.triangle_material.push_back(material);
  instances_.push_back(instance);
}

void HouseMeshBuilder::quad(const Vec3f& p0, const Vec3f& p1, const Vec3f& p2, const Vec3f& p3,
                            std::uint32_t material, std::uint32_t instance) {
  // planar UVs: metres along the first edge and along the last
  const Vec3f u_axis = (p1 - p0).normalized(), v_axis = (p3 - p0).normalized();
  auto uv = [&](const Vec3f& p) { return Vec2f((p - p0).dot(u_axis), -(p - p0).dot(v_axis)); };
  const std::uint32_t a = add_vertex(p0, uv(p0)), b = add_vertex(p1, uv(p1));
  const std::uint32_t c = add_vertex(p2, uv(p2)), d = add_vertex(p3, uv(p3));
  add_triangle(a, b, c, material, instance);
  add_triangle(a, c, d, material, instance);
}

void HouseMeshBuilder::box(const Box3f& box_m, const std::array<std::uint32_t, 6>& face_material, unsigned faces,
                           std::uint32_t instance) {
  const Vec3f& lo = box_m.min_m;
  const Vec3f& hi = box_m.max_m;
  auto corner = [&](int x, int y, int z) { return Vec3f(x ? hi.x() : lo.x(), y ? hi.y() : lo.y(), z ? hi.z() : lo.z()); };
  // each face counter-clockwise seen from outside
  const int kFace[6][4][3] = {
      {{0, 0, 1}, {0, 1, 1}, {0, 1, 0}, {0, 0, 0}},  // -x
      {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}},  // +x
      {{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}},  // -y
      {{0, 1, 1}, {1, 1, 1}, {1, 1, 0}, {0, 1, 0}},  // +y
      {{1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {1, 1, 0}},  // -z
      {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},  // +z
  };
  for (int f = 0; f < 6; ++f) {
    if ((faces & (1u << f)) == 0) continue;
    const auto& q = kFace[f];
    quad(corner(q[0][0], q[0][1], q[0][2]), corner(q[1][0], q[1][1], q[1][2]), corner(q[2][0], q[2][1], q[2][2]),
         corner(q[3][0], q[3][1], q[3][2]), face_material[f], instance);
  }
}

void HouseMeshBuilder::model(const TriangleMesh& model, const void* key, float yaw_deg, const Vec3f& offset_m,
                             std::uint32_t instance) {
  // the model's materials and textures, once per model
  auto found = material_offset_by_model_.find(key);
  if (found == material_offset_by_model_.end()) {
    const auto material_offset = static_cast<std::uint32_t>(mesh_.materials.size());
    const int texture_offset = static_cast<int>(mesh_.textures.size());
    for (Material material : model.materials) {
      if (material.texture >= 0) material.texture += texture_offset;
      mesh_.materials.push_back(material);
    }
    mesh_.textures.insert(mesh_.textures.end(), model.textures.begin(), model.textures.end());
    found = material_offset_by_model_.emplace(key, material_offset).first;
  }
  const std::uint32_t material_offset = found->second;

  float c = 1, s = 0;
  yaw_cos_sin(yaw_deg, &c, &s);
  const auto vertex_offset = static_cast<std::uint32_t>(mesh_.positions_m.size());
  for (size_t v = 0; v < model.positions_m.size(); ++v) {
    const Vec3f& p = model.positions_m[v];
    // rotation about +y: yaw 90 turns the model's front (+z) to +x
    const Vec3f turned(c * p.x() + s * p.z(), p.y(), -s * p.x() + c * p.z());
    add_vertex(turned + offset_m, model.uvs.empty() ? Vec2f::Zero().eval() : model.uvs[v]);
  }
  for (size_t t = 0; t < model.triangle_count(); ++t) {
    add_triangle(model.indices[3 * t] + vertex_offset, model.indices[3 * t + 1] + vertex_offset,
                 model.indices[3 * t + 2] + vertex_offset, model.triangle_material[t] + material_offset, instance);
  }
}

TriangleMesh HouseMeshBuilder::take_mesh() {
  bool textured = false;
  for (const Material& material : mesh_.materials) textured = textured || material.texture >= 0;
  if (!textured) mesh_.uvs.clear();
  TriangleMesh out = std::move(mesh_);
  mesh_ = TriangleMesh();
  material_by_name_.clear();
  material_offset_by_model_.clear();
  return out;
}

std::vector<std::uint32_t> HouseMeshBuilder::take_instances() {
  std::vector<std::uint32_t> out = std::move(instances_);
  instances_.clear();
  return out;
}

}  // namespace stegnav::scene
