#include "stegnav/dataset/object_visibility.hpp"

#include <algorithm>
#include <cmath>

#include "stegnav/core/error.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace stegnav::dataset {
namespace {

// The object's triangles as a mesh of its own (one plain material).
TriangleMesh object_mesh(const sim::SceneAsset& scene, std::uint32_t instance) {
  TriangleMesh mesh;
  mesh.materials.push_back(Material{"object", Vec3f::Ones(), -1});
  for (size_t t = 0; t < scene.mesh.triangle_count(); ++t) {
    if (scene.instance_of_triangle(t) != instance) continue;
    for (int corner = 0; corner < 3; ++corner) {
      mesh.indices.push_back(static_cast<std::uint32_t>(mesh.positions_m.size()));
      mesh.positions_m.push_back(scene.mesh.positions_m[scene.mesh.indices[3 * t + corner]]);
    }
    mesh.triangle_material.push_back(0);
  }
  return mesh;
}

struct PixelWindow {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1)
  bool box_in_frame = false;
};

// The pixels the box can cover: the bounding rectangle of its projected
// corners, or the whole image when a corner is behind the camera.
PixelWindow project_box(const Camera& camera, const Box3f& box) {
  const int w = camera.intrinsics.width_px, h = camera.intrinsics.height_px;
  const Eigen::Matrix3f R_camera_world = camera.R_world_camera().transpose();
  const double f = camera.intrinsics.focal_px();
  double min_x = 1e30, max_x = -1e30, min_y = 1e30, max_y = -1e30;
  for (int k = 0; k < 8; ++k) {
    const Vec3f corner((k & 1) ? box.max_m.x() : box.min_m.x(), (k & 2) ? box.max_m.y() : box.min_m.y(),
                       (k & 4) ? box.max_m.z() : box.min_m.z());
    const Vec3f p = R_camera_world * (corner - camera.pose.position_m);
    if (p.z() > -0.01f) return {0, 0, w, h, false};
    const double x = 0.5 * w + f * p.x() / -p.z(), y = 0.5 * h - f * p.y() / -p.z();
    min_x = std::min(min_x, x);
    max_x = std::max(max_x, x);
    min_y = std::min(min_y, y);
    max_y = std::max(max_y, y);
  }
  PixelWindow window;
  window.box_in_frame = min_x >= 0.0 && min_y >= 0.0 && max_x <= w && max_y <= h;
  window.x0 = std::clamp(static_cast<int>(std::floor(min_x)) - 1, 0, w);
  window.x1 = std::clamp(static_cast<int>(std::ceil(max_x)) + 1, 0, w);
  window.y0 = std::clamp(static_cast<int>(std::floor(min_y)) - 1, 0, h);
  window.y1 = std::clamp(static_cast<int>(std::ceil(max_y)) + 1, 0, h);
  return window;
}

}  // namespace

ObjectVisibility::ObjectVisibility(sim::RayCasterPtr scene, std::uint32_t instance)
    : scene_(std::move(scene)), instance_(instance) {
  TriangleMesh mesh = object_mesh(scene_->scene(), instance);
  if (mesh.triangle_count() == 0) {
    throw Error(cat(scene_->scene().name, ": instance ", instance, " has no triangles"));
  }
  box_ = mesh.bounds();
  alone_ = std::make_shared<const sim::RayCaster>(
      sim::make_scene_asset(cat(scene_->scene().name, "#", instance), std::move(mesh), {}, {}));
}

ObjectView ObjectVisibility::measure(const Camera& camera) const {
  ObjectView view;
  view.frame_px = static_cast<size_t>(camera.intrinsics.width_px) * camera.intrinsics.height_px;
  const PixelWindow window = project_box(camera, box_);
  view.box_in_frame = window.box_in_frame;
  const Eigen::Matrix3f R = camera.R_world_camera();
  const Vec3f& origin = camera.pose.position_m;
  const sim::SceneAsset& scene = scene_->scene();
  for (int y = window.y0; y < window.y1; ++y) {
    for (int x = window.x0; x < window.x1; ++x) {
      const Vec3f direction = R * camera.ray_camera(x, y);
      if (!alone_->occluded(origin, direction, 0.0f, 1e30f)) continue;
      ++view.unoccluded_px;
      const sim::RayHit hit = scene_->cast(origin, direction, 0.0f, 1e30f);
      if (hit.hit && scene.instance_of_triangle(hit.triangle) == instance_) ++view.visible_px;
    }
  }
  return view;
}

}  // namespace stegnav::dataset
