#include "osmesa_draw_mesh.hpp"

#include <algorithm>
#include <array>
#include <numeric>

#include "stegnav/core/error.hpp"

namespace stegnav::sim {
namespace {

// The low 10 bits of v, spread to every third bit.
std::uint32_t spread_bits(std::uint32_t v) {
  v &= 0x3ffu;
  v = (v | (v << 16)) & 0x030000ffu;
  v = (v | (v << 8)) & 0x0300f00fu;
  v = (v | (v << 4)) & 0x030c30c3u;
  v = (v | (v << 2)) & 0x09249249u;
  return v;
}

// 30-bit Morton code of a point in the box (10 bits an axis).
std::uint32_t morton_code(const Vec3f& p, const Box3f& box) {
  const Vec3f size = box.size_m().cwiseMax(1e-6f);
  std::uint32_t code = 0;
  for (int k = 0; k < 3; ++k) {
    const float unit = std::clamp((p[k] - box.min_m[k]) / size[k], 0.0f, 1.0f);
    code |= spread_bits(static_cast<std::uint32_t>(unit * 1023.0f)) << k;
  }
  return code;
}

// Draw order: by material, then along the Morton curve of the centroids.
std::vector<std::uint32_t> draw_order(const TriangleMesh& mesh) {
  const Box3f box = mesh.bounds();
  std::vector<std::uint64_t> keys(mesh.triangle_count());
  for (size_t t = 0; t < keys.size(); ++t) {
    const std::uint32_t* v = &mesh.indices[3 * t];
    const Vec3f centroid = (mesh.positions_m[v[0]] + mesh.positions_m[v[1]] + mesh.positions_m[v[2]]) / 3.0f;
    keys[t] = (std::uint64_t{mesh.triangle_material[t]} << 32) | morton_code(centroid, box);
  }
  std::vector<std::uint32_t> order(keys.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return keys[a] < keys[b]; });
  return order;
}

void append_normal(const TriangleMesh& mesh, const std::uint32_t* v, std::vector<float>* out) {
  const Eigen::Vector3d p0 = mesh.positions_m[v[0]].cast<double>();
  Eigen::Vector3d n =
      (mesh.positions_m[v[1]].cast<double>() - p0).cross(mesh.positions_m[v[2]].cast<double>() - p0);
  const double length = n.norm();
  if (length > 0.0) n /= length;  // degenerate triangles keep a zero normal (and draw nothing)
  out->insert(out->end(), {static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z()), 0.0f});
}

}  // namespace

DrawMesh make_draw_mesh(const SceneAsset& scene, std::uint32_t chunk_triangles) {
  STEGNAV_CHECK(chunk_triangles > 0, "draw chunks need at least one triangle");
  const TriangleMesh& mesh = scene.mesh;
  mesh.validate(cat("scene '", scene.name, "'"));
  if (!scene.triangle_instance.empty() && scene.triangle_instance.size() != mesh.triangle_count()) {
    throw Error(cat("scene '", scene.name, "': ", scene.triangle_instance.size(), " triangle instances for ",
                    mesh.triangle_count(), " triangles"));
  }
  DrawMesh out;
  out.positions_m = mesh.positions_m;
  out.uvs = mesh.uvs;
  out.vertex_triangle.assign(mesh.vertex_count(), 0u);
  std::vector<bool> claimed(mesh.vertex_count(), false);
  const size_t triangles = mesh.triangle_count();
  out.indices.reserve(3 * triangles);
  out.triangle_instance.reserve(triangles);
  out.triangle_normal.reserve(4 * triangles);

  const std::vector<std::uint32_t> order = draw_order(mesh);
  for (size_t i = 0; i < triangles; ++i) {
    const std::uint32_t t = order[i];
    std::array<std::uint32_t, 3> v = {mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]};
    // the provoking vertex: the first corner no other triangle provokes with,
    // else a copy of corner 0; a rotation keeps the winding
    int k = 0;
    while (k < 3 && claimed[v[k]]) ++k;
    if (k == 3) {
      out.positions_m.push_back(mesh.positions_m[v[0]]);
      if (!out.uvs.empty()) out.uvs.push_back(mesh.uvs[v[0]]);
      out.vertex_triangle.push_back(0u);
      claimed.push_back(false);
      v[0] = static_cast<std::uint32_t>(out.positions_m.size() - 1);
      k = 0;
    }
    std::rotate(v.begin(), v.begin() + k, v.end());
    claimed[v[0]] = true;
    out.vertex_triangle[v[0]] = static_cast<std::uint32_t>(i);
    out.indices.insert(out.indices.end(), v.begin(), v.end());
    out.triangle_instance.push_back(scene.instance_of_triangle(t));
    append_normal(mesh, &mesh.indices[3 * t], &out.triangle_normal);

    const std::uint32_t material = mesh.triangle_material[t];
    if (out.chunks.empty() || out.chunks.back().material != material ||
        out.chunks.back().triangle_count == chunk_triangles) {
      DrawChunk chunk;
      chunk.material = material;
      chunk.first_triangle = static_cast<std::uint32_t>(i);
      out.chunks.push_back(chunk);
    }
    DrawChunk& chunk = out.chunks.back();
    ++chunk.triangle_count;
    for (std::uint32_t corner : v) chunk.bounds.extend(out.positions_m[corner]);
  }
  return out;
}

bool outside_view(const Box3f& box, const Camera& camera, double near_m) {
  if (box.empty()) return true;
  const Eigen::Matrix3f R_camera_world = camera.R_world_camera().transpose();
  std::array<Vec3f, 8> corners;
  for (int i = 0; i < 8; ++i) {
    const Vec3f corner((i & 1) ? box.max_m.x() : box.min_m.x(), (i & 2) ? box.max_m.y() : box.min_m.y(),
                       (i & 4) ? box.max_m.z() : box.min_m.z());
    corners[i] = R_camera_world * (corner - camera.pose.position_m);
  }
  // half the image's extent at unit depth, widened a little to stay conservative
  const double f = camera.intrinsics.focal_px();
  const float half_x = static_cast<float>(1.001 * 0.5 * camera.intrinsics.width_px / f);
  const float half_y = static_cast<float>(1.001 * 0.5 * camera.intrinsics.height_px / f);
  constexpr float kSlack_m = 1e-3f;
  // the box is outside when all its corners are outside one plane
  auto all_outside = [&](auto outside) {
    return std::all_of(corners.begin(), corners.end(), outside);
  };
  const float near = static_cast<float>(near_m);
  return all_outside([&](const Vec3f& p) { return -p.z() < near - kSlack_m; }) ||
         all_outside([&](const Vec3f& p) { return p.x() < -half_x * -p.z() - kSlack_m; }) ||
         all_outside([&](const Vec3f& p) { return p.x() > half_x * -p.z() + kSlack_m; }) ||
         all_outside([&](const Vec3f& p) { return p.y() < -half_y * -p.z() - kSlack_m; }) ||
         all_outside([&](const Vec3f& p) { return p.y() > half_y * -p.z() + kSlack_m; });
}

}  // namespace stegnav::sim
