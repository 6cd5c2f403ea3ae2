#include "support/mesh_builders.hpp"

#include "stegnav/scene/shapes.hpp"

#include <cmath>

#include "stegnav/core/error.hpp"

namespace stegnav::test {
namespace {

// Appends one vertex, with a UV and a white colour when the mesh carries them.
std::uint32_t add_vertex(TriangleMesh* mesh, const Vec3f& p_m, const Vec2f& uv) {
  const bool with_uvs = !mesh->uvs.empty();
  const bool with_colors = !mesh->colors.empty();
  mesh->positions_m.push_back(p_m);
  if (with_uvs) mesh->uvs.push_back(uv);
  if (with_colors) mesh->colors.push_back(Vec3f::Ones());
  return static_cast<std::uint32_t>(mesh->positions_m.size() - 1);
}

void add_triangle(TriangleMesh* mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c,
                  std::uint32_t material) {
  mesh->indices.insert(mesh->indices.end(), {a, b, c});
  mesh->triangle_material.push_back(material);
}

// The sphere's vertex at stack i (0 = top pole) and slice j.
Vec3f sphere_point(const Vec3f& center_m, float radius_m, int i, int j, int slices, int stacks) {
  const double theta = kPi * i / stacks;
  const double phi = 2.0 * kPi * j / slices;
  return center_m + radius_m * Vec3f(static_cast<float>(std::sin(theta) * std::cos(phi)),
                                     static_cast<float>(std::cos(theta)),
                                     static_cast<float>(std::sin(theta) * std::sin(phi)));
}

}  // namespace

std::uint32_t add_material(TriangleMesh* mesh, const std::string& name, const Vec3f& base_color) {
  return scene::append_material(mesh, name, base_color);
}

void add_quad(TriangleMesh* mesh, const Vec3f& p0, const Vec3f& p1, const Vec3f& p2,
              const Vec3f& p3, std::uint32_t material) {
  const std::uint32_t a = add_vertex(mesh, p0, Vec2f(0.0f, 1.0f));
  const std::uint32_t b = add_vertex(mesh, p1, Vec2f(1.0f, 1.0f));
  const std::uint32_t c = add_vertex(mesh, p2, Vec2f(1.0f, 0.0f));
  const std::uint32_t d = add_vertex(mesh, p3, Vec2f(0.0f, 0.0f));
  add_triangle(mesh, a, b, c, material);
  add_triangle(mesh, a, c, d, material);
}

void add_box(TriangleMesh* mesh, const Vec3f& min_m, const Vec3f& max_m, std::uint32_t material) {
  scene::append_box(mesh, min_m, max_m, material);
}

void add_uv_sphere(TriangleMesh* mesh, const Vec3f& center_m, float radius_m, int slices,
                   int stacks, std::uint32_t material) {
  STEGNAV_CHECK(slices >= 3 && stacks >= 2, "a UV sphere needs >= 3 slices and >= 2 stacks");
  // a (stacks + 1) x (slices + 1) vertex grid; the seam column is duplicated for the UVs
  const auto first = static_cast<std::uint32_t>(mesh->positions_m.size());
  for (int i = 0; i <= stacks; ++i) {
    for (int j = 0; j <= slices; ++j) {
      const Vec2f uv(static_cast<float>(j) / slices, static_cast<float>(i) / stacks);
      add_vertex(mesh, sphere_point(center_m, radius_m, i, j, slices, stacks), uv);
    }
  }
  // each band cell (i, j) -> two triangles, but one at either pole (the other is degenerate)
  auto vertex = [&](int i, int j) { return first + static_cast<std::uint32_t>(i * (slices + 1) + j); };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = vertex(i, j), b = vertex(i, j + 1);
      const std::uint32_t c = vertex(i + 1, j + 1), d = vertex(i + 1, j);
      if (i > 0) add_triangle(mesh, a, b, c, material);
      if (i < stacks - 1) add_triangle(mesh, a, c, d, material);
    }
  }
}

TriangleMesh make_plane(const Vec2f& min_xz_m, const Vec2f& max_xz_m, float y_m, int cells) {
  STEGNAV_CHECK(cells >= 1, "a plane needs at least one cell");
  TriangleMesh mesh;
  const std::uint32_t floor = add_material(&mesh, "floor", Vec3f(0.6f, 0.6f, 0.6f));
  const Vec2f step = (max_xz_m - min_xz_m) / static_cast<float>(cells);
  for (int iz = 0; iz < cells; ++iz) {
    for (int ix = 0; ix < cells; ++ix) {
      const float x0 = min_xz_m.x() + ix * step.x(), x1 = x0 + step.x();
      const float z0 = min_xz_m.y() + iz * step.y(), z1 = z0 + step.y();
      // counter-clockwise seen from above (+y): -z is "up" in the picture
      add_quad(&mesh, Vec3f(x0, y_m, z1), Vec3f(x1, y_m, z1), Vec3f(x1, y_m, z0),
               Vec3f(x0, y_m, z0), floor);
    }
  }
  return mesh;
}

TriangleMesh make_room(float width_x_m, float depth_z_m, float height_m, float wall_thickness_m,
                       Ceiling ceiling) {
  TriangleMesh mesh;
  add_material(&mesh, "floor", Vec3f(0.6f, 0.6f, 0.6f));
  add_material(&mesh, "wall", Vec3f(0.8f, 0.7f, 0.6f));
  const float x = 0.5f * width_x_m, z = 0.5f * depth_z_m, h = height_m, t = wall_thickness_m;
  // the floor slab under everything, then the walls standing on it
  add_box(&mesh, Vec3f(-x - t, -t, -z - t), Vec3f(x + t, 0.0f, z + t), kRoomFloorMaterial);
  add_box(&mesh, Vec3f(-x - t, 0.0f, -z - t), Vec3f(-x, h, z + t), kRoomWallMaterial);
  add_box(&mesh, Vec3f(x, 0.0f, -z - t), Vec3f(x + t, h, z + t), kRoomWallMaterial);
  add_box(&mesh, Vec3f(-x, 0.0f, -z - t), Vec3f(x, h, -z), kRoomWallMaterial);
  add_box(&mesh, Vec3f(-x, 0.0f, z), Vec3f(x, h, z + t), kRoomWallMaterial);
  if (ceiling == Ceiling::closed) {
    add_material(&mesh, "ceiling", Vec3f(0.9f, 0.9f, 0.9f));
    add_box(&mesh, Vec3f(-x - t, h, -z - t), Vec3f(x + t, h + t, z + t), kRoomCeilingMaterial);
  }
  return mesh;
}

RgbImage make_checker_image(int cell_px) {
  STEGNAV_CHECK(cell_px >= 1, "checker cells need at least one pixel");
  RgbImage image(2 * cell_px, 2 * cell_px);
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const auto& color = kChecker[y / cell_px][x / cell_px];
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = color[c];
    }
  }
  return image;
}

TriangleMesh make_textured_quad(float size_m, const Vec3f& center_m, int cell_px) {
  TriangleMesh mesh;
  mesh.textures.push_back(Texture{"checker", make_checker_image(cell_px)});
  add_material(&mesh, "checker", Vec3f::Ones());
  mesh.materials[0].texture = 0;
  // corners bottom-left, bottom-right, top-right, top-left seen from +z
  const float s = 0.5f * size_m;
  mesh.positions_m = {center_m + Vec3f(-s, -s, 0.0f), center_m + Vec3f(s, -s, 0.0f),
                      center_m + Vec3f(s, s, 0.0f), center_m + Vec3f(-s, s, 0.0f)};
  mesh.uvs = {Vec2f(0.0f, 1.0f), Vec2f(1.0f, 1.0f), Vec2f(1.0f, 0.0f), Vec2f(0.0f, 0.0f)};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  mesh.triangle_material = {0, 0};
  return mesh;
}

TriangleMesh make_tessellated_scene(size_t min_triangles) {
  constexpr int kSpheres = 16;
  TriangleMesh mesh = make_room(8.0f, 8.0f, 3.0f, 0.2f);
  // the smallest tessellation (slices = 2 * stacks) giving enough triangles
  int stacks = 4;
  auto total = [&](int s) { return mesh.triangle_count() + size_t{kSpheres} * 2 * s * (2 * s - 2); };
  while (total(stacks) < min_triangles) ++stacks;

  const std::array<Vec3f, 4> colors = {Vec3f(0.8f, 0.2f, 0.2f), Vec3f(0.2f, 0.7f, 0.3f),
                                       Vec3f(0.2f, 0.3f, 0.8f), Vec3f(0.8f, 0.7f, 0.2f)};
  std::array<std::uint32_t, 4> materials{};
  for (size_t k = 0; k < colors.size(); ++k) {
    materials[k] = add_material(&mesh, cat("sphere_", k), colors[k]);
  }
  for (int k = 0; k < kSpheres; ++k) {
    const Vec3f center(-3.0f + 2.0f * (k % 4), 0.6f, -3.0f + 2.0f * (k / 4));
    add_uv_sphere(&mesh, center, 0.5f, 2 * stacks, stacks, materials[k % 4]);
  }
  return mesh;
}


Vec3f triangle_corner(const TriangleMesh& mesh, size_t t, int k) { return mesh.positions_m[mesh.indices[3 * t + k]]; }

double signed_volume(const TriangleMesh& mesh) {
  double volume = 0.0;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    volume += triangle_corner(mesh, t, 0).dot(triangle_corner(mesh, t, 1).cross(triangle_corner(mesh, t, 2))) / 6.0;
  }
  return volume;
}

}  // namespace stegnav::test
