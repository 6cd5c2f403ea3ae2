#include "stegnav/mapping/back_projection.hpp"

#include <algorithm>
#include <cmath>

#include "stegnav/core/error.hpp"

namespace stegnav::mapping {

void BackProjectionConfig::validate(const std::string& where) const {
  const auto require = [&](bool ok, const char* field, double value, const char* requirement) {
    if (!ok) throw Error(cat(where, ": ", field, " = ", value, ": must be ", requirement));
  };
  require(stride_px >= 1 && stride_px <= 64, "stride_px", stride_px, "in [1, 64]");
  require(min_depth_m >= 0.0f, "min_depth_m", min_depth_m, ">= 0");
  require(max_depth_m > min_depth_m, "max_depth_m", max_depth_m, "> min_depth_m");
  require(depth_window_m > 0.0f, "depth_window_m", depth_window_m, "> 0");
  require(box_quantile >= 0.0f && box_quantile < 0.5f, "box_quantile", box_quantile, "in [0, 0.5)");
}

Vec3f back_project_pixel(const Camera& camera, int x_px, int y_px, float depth_m) {
  return camera.pose.position_m + camera.R_world_camera() * (depth_m * camera.ray_camera(x_px, y_px));
}

DetectionPoints back_project_detection(const Camera& camera, const DepthImage& depth,
                                       const Detection& detection, const BackProjectionConfig& config) {
  const Box2i& box = detection.box;
  if (detection.mask.width() != box.width_px() || detection.mask.height() != box.height_px()) {
    throw Error(cat("detection '", detection.category, "': mask is ", detection.mask.width(), "x",
                    detection.mask.height(), " px, its box ", box.width_px(), "x", box.height_px(), " px"));
  }
  if (depth.width() != camera.intrinsics.width_px || depth.height() != camera.intrinsics.height_px) {
    throw Error(cat("depth image is ", depth.width(), "x", depth.height(), " px, the camera ",
                    camera.intrinsics.width_px, "x", camera.intrinsics.height_px, " px"));
  }
  DetectionPoints out;
  // sample the mask: pixel coordinates and depths in range
  struct Sample {
    int x, y;
    float d;
  };
  std::vector<Sample> samples;
  const int stride = config.stride_px;
  for (int my = 0; my < box.height_px(); ++my) {
    const std::uint8_t* row = detection.mask.pixel(0, my);
    const int y = box.y0 + my;
    for (int mx = 0; mx < box.width_px(); ++mx) {
      if (row[mx] == 0) continue;
      ++out.mask_area_px;
      const int x = box.x0 + mx;
      if (x % stride != 0 || y % stride != 0) continue;
      if (x < 0 || y < 0 || x >= depth.width() || y >= depth.height()) continue;
      const float d = depth.at(x, y);
      if (!(d >= config.min_depth_m && d <= config.max_depth_m) || d <= 0.0f) continue;
      samples.push_back({x, y, d});
    }
  }
  if (samples.empty()) return out;
  // median depth, then the depth window around it
  std::vector<float> depths(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) depths[i] = samples[i].d;
  const size_t mid = depths.size() / 2;
  std::nth_element(depths.begin(), depths.begin() + mid, depths.end());
  out.median_depth_m = depths[mid];
  // lift the kept pixels: p = C + R * (d * ray), ray computed without trig per pixel
  const Eigen::Matrix3f R = camera.R_world_camera();
  const float f = static_cast<float>(camera.intrinsics.focal_px());
  const float cx = 0.5f * camera.intrinsics.width_px, cy = 0.5f * camera.intrinsics.height_px;
  out.points_m.reserve(samples.size());
  for (const Sample& s : samples) {
    if (std::abs(s.d - out.median_depth_m) > config.depth_window_m) continue;
    const Vec3f ray((s.x + 0.5f - cx) / f, -(s.y + 0.5f - cy) / f, -1.0f);
    out.points_m.push_back(camera.pose.position_m + R * (s.d * ray));
  }
  return out;
}

Box3f robust_box(const std::vector<Vec3f>& points_m, float quantile) {
  STEGNAV_CHECK(quantile >= 0.0f && quantile < 0.5f, "robust_box: quantile must be in [0, 0.5)");
  Box3f box;
  if (points_m.empty()) return box;
  const size_t n = points_m.size();
  const size_t lo = static_cast<size_t>(std::floor(quantile * (n - 1)));
  const size_t hi = n - 1 - lo;
  std::vector<float> axis(n);
  for (int a = 0; a < 3; ++a) {
    for (size_t i = 0; i < n; ++i) axis[i] = points_m[i][a];
    if (lo == 0) {
      const auto [mn, mx] = std::minmax_element(axis.begin(), axis.end());
      box.min_m[a] = *mn;
      box.max_m[a] = *mx;
      continue;
    }
    std::nth_element(axis.begin(), axis.begin() + lo, axis.end());
    box.min_m[a] = axis[lo];
    std::nth_element(axis.begin() + lo, axis.begin() + hi, axis.end());
    box.max_m[a] = axis[hi];
  }
  return box;
}

}  // namespace stegnav::mapping
