#include "stegnav/dataset/view_points.hpp"

#include <algorithm>
#include <cmath>

#include "stegnav/dataset/camera_rotation.hpp"
#include "stegnav/sim/navmesh_raster.hpp"

namespace stegnav::dataset {
namespace {

// Horizontal distance from a point to the box's footprint (0 inside).
double footprint_distance_m(const Box3f& box, float x, float z) {
  const double dx = std::max({0.0f, box.min_m.x() - x, x - box.max_m.x()});
  const double dz = std::max({0.0f, box.min_m.z() - z, z - box.max_m.z()});
  return std::hypot(dx, dz);
}

}  // namespace

std::vector<ViewCell> view_cells(const sim::NavMesh& navmesh, const Box3f& box, const ViewPointConfig& config) {
  const Vec3f centre = box.center_m();
  const double s = config.spacing_m;
  const int reach_x = static_cast<int>(std::ceil((0.5 * box.size_m().x() + config.distance_m) / s));
  const int reach_z = static_cast<int>(std::ceil((0.5 * box.size_m().z() + config.distance_m) / s));
  // lattice points centre + (i, j) * s, for |i| <= reach_x, |j| <= reach_z
  sim::NavLattice lattice;
  lattice.spacing_m = s;
  lattice.origin_xz_m = Vec2f(static_cast<float>(centre.x() - (reach_x + 0.5) * s),
                              static_cast<float>(centre.z() - (reach_z + 0.5) * s));
  lattice.size_x = 2 * reach_x + 1;
  lattice.size_z = 2 * reach_z + 1;
  const sim::NavMeshRaster raster(navmesh, lattice);
  const float lowest = box.min_m.y() - static_cast<float>(config.max_floor_below_m);
  const float highest = box.min_m.y() + 0.2f;
  std::vector<ViewCell> cells;
  raster.for_each([&](int i, int j, const sim::NavSample& sample) {
    const Vec3f p = raster.position_m(i, j, sample);
    if (footprint_distance_m(box, p.x(), p.z()) > config.distance_m) return;
    if (sample.y_m >= lowest && sample.y_m <= highest) cells.push_back({p, sample.island});
  });
  return cells;
}

Camera iou_camera(const Vec3f& position_m, const Box3f& box, const ViewPointConfig& config) {
  Camera camera;
  camera.intrinsics = config.camera;
  camera.pose.position_m = position_m + Vec3f(0.0f, static_cast<float>(config.camera_height_m), 0.0f);
  camera.pose.yaw_deg = yaw_towards_deg(camera.pose.position_m, box.center_m());
  camera.pose.pitch_deg = std::clamp(pitch_towards_deg(camera.pose.position_m, box.center_m()), -80.0, 80.0);
  return camera;
}

ViewPoint measure_view_point(const ObjectVisibility& object, const Vec3f& position_m, const ViewPointConfig& config,
                             bool* kept) {
  const Camera camera = iou_camera(position_m, object.box(), config);
  const ObjectView view = object.measure(camera);
  ViewPoint point;
  point.agent_state.position_m = position_m;
  point.agent_state.rotation_xyzw = camera_rotation_xyzw(camera.pose.yaw_deg, 0.0);
  point.iou = view.visible_fraction();
  *kept = point.iou >= config.min_iou && view.visible_px >= static_cast<size_t>(config.min_visible_px);
  return point;
}

}  // namespace stegnav::dataset
