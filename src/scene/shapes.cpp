#include "stegnav/scene/shapes.hpp"

#include <cmath>
#include <vector>

#include "stegnav/core/error.hpp"

namespace stegnav::scene {
namespace {

// Appends one vertex (with a default UV and colour when the mesh has them).
std::uint32_t add_vertex(TriangleMesh* mesh, const Vec3f& p_m) {
  const bool with_uvs = !mesh->uvs.empty();
  const bool with_colors = !mesh->colors.empty();
  mesh->positions_m.push_back(p_m);
  if (with_uvs) mesh->uvs.push_back(Vec2f::Zero());
  if (with_colors) mesh->colors.push_back(Vec3f::Ones());
  return static_cast<std::uint32_t>(mesh->positions_m.size() - 1);
}

void add_triangle(TriangleMesh* mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                  std::uint32_t material) {
  mesh->indices.insert(mesh->indices.end(), {a, b, c});
  mesh->triangle_material.push_back(material);
}

// Quad p0 p1 p2 p3, counter-clockwise seen from its front.
void add_quad(TriangleMesh* mesh, const Vec3f& p0, const Vec3f& p1, const Vec3f& p2, const Vec3f& p3,
              std::uint32_t material) {
  const std::uint32_t a = add_vertex(mesh, p0);
  const std::uint32_t b = add_vertex(mesh, p1);
  const std::uint32_t c = add_vertex(mesh, p2);
  const std::uint32_t d = add_vertex(mesh, p3);
  add_triangle(mesh, a, b, c, material);
  add_triangle(mesh, a, c, d, material);
}

// The point at `angle` on the circle of `radius` around `center` in the plane
// across `axis`; (u, v, axis) is a right-handed frame.
Vec3f circle_point(const Vec3f& center, Axis axis, float radius, double angle) {
  const int a = static_cast<int>(axis);
  const int u = (a + 1) % 3;
  const int v = (a + 2) % 3;
  Vec3f p = center;
  p[u] += radius * static_cast<float>(std::cos(angle));
  p[v] += radius * static_cast<float>(std::sin(angle));
  return p;
}

}  // namespace

std::uint32_t append_material(TriangleMesh* mesh, const std::string& name, const Vec3f& base_color) {
  Material material;
  material.name = name;
  material.base_color = base_color;
  mesh->materials.push_back(material);
  return static_cast<std::uint32_t>(mesh->materials.size() - 1);
}

void append_box(TriangleMesh* mesh, const Vec3f& min_m, const Vec3f& max_m, std::uint32_t material) {
  // one face per axis and side; tangents (u, v) with u x v = the outward normal
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const int u = side == 1 ? (axis + 1) % 3 : (axis + 2) % 3;
      const int v = side == 1 ? (axis + 2) % 3 : (axis + 1) % 3;
      auto corner = [&](int du, int dv) {
        Vec3f p;
        p[axis] = side == 1 ? max_m[axis] : min_m[axis];
        p[u] = du == 1 ? max_m[u] : min_m[u];
        p[v] = dv == 1 ? max_m[v] : min_m[v];
        return p;
      };
      add_quad(mesh, corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1), material);
    }
  }
}

void append_frustum(TriangleMesh* mesh, const Vec3f& base_center_m, Axis axis, float bottom_radius_m,
                    float top_radius_m, float length_m, int segments, std::uint32_t material) {
  STEGNAV_CHECK(segments >= 3, "a frustum needs >= 3 segments");
  Vec3f top_center = base_center_m;
  top_center[static_cast<int>(axis)] += length_m;
  // the two rims, then the centres of the caps
  std::vector<std::uint32_t> bottom(segments), top(segments);
  for (int s = 0; s < segments; ++s) {
    const double angle = 2.0 * kPi * s / segments;
    bottom[s] = add_vertex(mesh, circle_point(base_center_m, axis, bottom_radius_m, angle));
    top[s] = add_vertex(mesh, circle_point(top_center, axis, top_radius_m, angle));
  }
  const std::uint32_t bottom_center = add_vertex(mesh, base_center_m);
  const std::uint32_t top_cap_center = add_vertex(mesh, top_center);
  // sides face outwards; the top cap faces +axis, the bottom cap -axis
  for (int s = 0; s < segments; ++s) {
    const int n = (s + 1) % segments;
    add_triangle(mesh, bottom[s], bottom[n], top[n], material);
    add_triangle(mesh, bottom[s], top[n], top[s], material);
    add_triangle(mesh, top_cap_center, top[s], top[n], material);
    add_triangle(mesh, bottom_center, bottom[n], bottom[s], material);
  }
}

void append_cylinder(TriangleMesh* mesh, const Vec3f& base_center_m, Axis axis, float radius_m,
                     float length_m, int segments, std::uint32_t material) {
  append_frustum(mesh, base_center_m, axis, radius_m, radius_m, length_m, segments, material);
}

void append_ellipsoid(TriangleMesh* mesh, const Vec3f& center_m, const Vec3f& radii_m, int slices,
                      int stacks, std::uint32_t material) {
  STEGNAV_CHECK(slices >= 3 && stacks >= 2, "an ellipsoid needs >= 3 slices and >= 2 stacks");
  // a (stacks + 1) x slices vertex grid, row 0 at the top pole
  const auto first = static_cast<std::uint32_t>(mesh->positions_m.size());
  for (int i = 0; i <= stacks; ++i) {
    const double theta = kPi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double phi = 2.0 * kPi * j / slices;
      const Vec3f unit(static_cast<float>(std::sin(theta) * std::cos(phi)),
                       static_cast<float>(std::cos(theta)),
                       static_cast<float>(std::sin(theta) * std::sin(phi)));
      add_vertex(mesh, center_m + unit.cwiseProduct(radii_m));
    }
  }
  auto at = [&](int i, int j) { return first + static_cast<std::uint32_t>(i * slices + j % slices); };
  // quads between rows, counter-clockwise seen from outside; the pole rows degenerate to triangles
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      if (i > 0) add_triangle(mesh, at(i, j), at(i, j + 1), at(i + 1, j + 1), material);
      if (i + 1 < stacks) add_triangle(mesh, at(i, j), at(i + 1, j + 1), at(i + 1, j), material);
    }
  }
}

}  // namespace stegnav::scene
