#pragma once
// A detection's masked depth pixels lifted into world points, and the robust
// 3D box of those points. Only the view's own depth and camera pose are used.
#include <string>
#include <vector>

#include "stegnav/core/camera.hpp"
#include "stegnav/core/detection.hpp"
#include "stegnav/core/geometry.hpp"
#include "stegnav/core/image.hpp"

namespace stegnav::mapping {

struct BackProjectionConfig {
  int stride_px = 2;            // every stride-th mask pixel in x and in y is lifted, >= 1
  float min_depth_m = 0.1f;     // depths below this (in metres) are ignored, >= 0
  float max_depth_m = 6.0f;     // depths beyond this (in metres) are ignored, > min_depth_m
  // pixels farther than this (in metres) from the mask's median depth are
  // dropped as background leaking through the mask, > 0
  float depth_window_m = 1.2f;
  // the box spans the [q, 1 - q] quantiles of the points along each axis, in [0, 0.5)
  float box_quantile = 0.02f;
  // Throws stegnav::Error naming `where` and the bad field.
  void validate(const std::string& where) const;
  // The field list: read, written and compared through it (core/config_fields.hpp).
  template <typename Archive>
  void serialize(Archive* a) {
    a->field("stride_px", &stride_px);
    a->field("min_depth_m", &min_depth_m);
    a->field("max_depth_m", &max_depth_m);
    a->field("depth_window_m", &depth_window_m);
    a->field("box_quantile", &box_quantile);
  }
};

// The world point of frame pixel (x_px, y_px) at z-depth depth_m.
Vec3f back_project_pixel(const Camera& camera, int x_px, int y_px, float depth_m);

struct DetectionPoints {
  std::vector<Vec3f> points_m;  // world points (in metres) that passed the filters
  float median_depth_m = 0.0f;  // median z-depth of the sampled mask pixels (0 when none)
  int mask_area_px = 0;         // non-zero mask pixels (all of them, not only the sampled)
};

// The sampled mask pixels of `detection` with a depth in range and within
// the depth window around their median, in world coordinates. The mask is
// cropped to the detection's box (see core/detection.hpp); pixels outside the
// frame are skipped. Throws stegnav::Error when the mask size does not match
// the box or the depth image does not match the camera.
DetectionPoints back_project_detection(const Camera& camera, const DepthImage& depth,
                                       const Detection& detection, const BackProjectionConfig& config);

// The axis-aligned box spanning the [quantile, 1 - quantile] range of the
// points along each axis (empty for no points). quantile in [0, 0.5).
Box3f robust_box(const std::vector<Vec3f>& points_m, float quantile);

}  // namespace stegnav::mapping
