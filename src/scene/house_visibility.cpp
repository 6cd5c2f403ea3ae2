#include "house_visibility.hpp"

#include <algorithm>
#include <cmath>

#include "stegnav/sim/navmesh_raster.hpp"

namespace stegnav::scene {
namespace {

// Horizontal distance (in metres) from p to the box seen from above; 0 inside.
float distance_to_footprint_m(const Box3f& box, const Vec3f& p) {
  const float dx = std::max({0.0f, box.min_m.x() - p.x(), p.x() - box.max_m.x()});
  const float dz = std::max({0.0f, box.min_m.z() - p.z(), p.z() - box.max_m.z()});
  return std::hypot(dx, dz);
}

constexpr double kCandidateSpacing_m = 0.05;

// Navmesh points of the largest island near the box, row by row.
std::vector<Vec3f> candidates(const sim::NavMesh& navmesh, const Box3f& box, const HouseValidationConfig& config) {
  const float reach = static_cast<float>(config.view_distance_m);
  Box3f window = box;
  window.min_m -= Vec3f(reach, 0.0f, reach);
  window.max_m += Vec3f(reach, 0.0f, reach);
  const sim::NavMeshRaster raster(navmesh, sim::NavLattice::covering(window, kCandidateSpacing_m));
  std::vector<Vec3f> out;
  raster.for_each([&](int i, int j, const sim::NavSample& sample) {
    if (sample.island != 0) return;
    const Vec3f p = raster.position_m(i, j, sample);
    const float d = distance_to_footprint_m(box, p);
    if (d > 0.0f && d <= reach) out.push_back(p);
  });
  return out;
}

// The centre, the face centres and the corners, the last two pulled 20%
// towards the centre so that they lie inside the object's box.
std::vector<Vec3f> target_points(const Box3f& box) {
  const Vec3f c = box.center_m();
  const Vec3f h = 0.8f * 0.5f * box.size_m();
  std::vector<Vec3f> points = {c, c + Vec3f(0, h.y(), 0)};
  for (int axis : {0, 2, 1}) {
    for (float sign : {-1.0f, 1.0f}) {
      Vec3f p = c;
      p[axis] += sign * h[axis];
      if (!(axis == 1 && sign > 0)) points.push_back(p);  // the top centre is already second
    }
  }
  for (int k = 0; k < 8; ++k) {
    points.push_back(c + Vec3f((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y(), (k & 4) ? h.z() : -h.z()));
  }
  return points;
}

bool sees(const sim::RayCaster& caster, const Vec3f& eye, const std::vector<Vec3f>& targets, float box_diagonal_m,
          std::uint32_t instance) {
  for (const Vec3f& target : targets) {
    const Vec3f d = target - eye;
    const float distance = d.norm();
    if (distance < 1e-4f) continue;
    const sim::RayHit hit = caster.cast(eye, d / distance, 0.0f, distance + box_diagonal_m);
    if (hit.hit && caster.scene().instance_of_triangle(hit.triangle) == instance) return true;
  }
  return false;
}

}  // namespace

std::vector<Vec3f> view_points_of(const sim::RayCaster& caster, const sim::NavMesh& navmesh, const Box3f& box_m,
                                  std::uint32_t instance, const HouseValidationConfig& config) {
  const std::vector<Vec3f> all = candidates(navmesh, box_m, config);
  const std::vector<Vec3f> targets = target_points(box_m);
  const float diagonal = box_m.size_m().norm();
  // an even spread over the candidates when there are more than we try
  const size_t tries = std::min(all.size(), static_cast<size_t>(config.max_view_candidates));
  std::vector<Vec3f> seen;
  for (size_t k = 0; k < tries && seen.size() < static_cast<size_t>(config.view_points_kept); ++k) {
    const Vec3f& feet = all[k * all.size() / tries];
    const Vec3f eye = feet + Vec3f(0.0f, static_cast<float>(config.camera_height_m), 0.0f);
    if (sees(caster, eye, targets, diagonal, instance)) seen.push_back(feet);
  }
  return seen;
}

}  // namespace stegnav::scene
