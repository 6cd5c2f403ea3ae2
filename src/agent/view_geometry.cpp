#include "stegnav/agent/view_geometry.hpp"

#include <algorithm>
#include <vector>

namespace stegnav::agent {

std::optional<float> median_depth_m(const View& view, const Detection& d) {
  std::vector<float> depths;
  for (int y = 0; y < d.mask.height(); ++y) {
    for (int x = 0; x < d.mask.width(); ++x) {
      if (d.mask.at(x, y) == 0) continue;
      const int fx = d.box.x0 + x;
      const int fy = d.box.y0 + y;
      if (fx < 0 || fy < 0 || fx >= view.depth.width() || fy >= view.depth.height()) continue;
      const float z = view.depth.at(fx, fy);
      if (z > 0.0f) depths.push_back(z);
    }
  }
  if (depths.empty()) return std::nullopt;
  auto middle = depths.begin() + static_cast<std::ptrdiff_t>(depths.size() / 2);
  std::nth_element(depths.begin(), middle, depths.end());
  return *middle;
}

std::optional<Vec3f> detection_point(const View& view, const Detection& d) {
  const std::optional<float> depth = median_depth_m(view, d);
  if (!depth) return std::nullopt;
  const double cx = 0.5 * (d.box.x0 + d.box.x1);
  const double cy = 0.5 * (d.box.y0 + d.box.y1);
  const Vec3f ray = view.camera.ray_camera(cx, cy);
  return Vec3f(view.camera.pose.position_m + view.camera.R_world_camera() * (ray * *depth));
}

std::optional<Vec3f> detection_point(const View& view, const std::string& category) {
  const Detection* best = nullptr;
  for (const Detection& d : view.detections) {
    if (d.category == category && (best == nullptr || d.confidence > best->confidence)) best = &d;
  }
  if (best == nullptr) return std::nullopt;
  return detection_point(view, *best);
}

}  // namespace stegnav::agent
