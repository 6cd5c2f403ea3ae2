#pragma once
// Views written by hand for the mapping tests: a camera and a depth image
// in which rectangles of pixels are flat patches at a given z-depth, each
// with its own detection (full mask) and colour.
#include <array>
#include <string>

#include "stegnav/core/observation.hpp"

namespace stegnav::test {

inline Camera level_camera(const Vec3f& position_m, double yaw_deg, int size_px = 64, double hfov_deg = 90.0) {
  Camera camera;
  camera.intrinsics.width_px = camera.intrinsics.height_px = size_px;
  camera.intrinsics.hfov_deg = hfov_deg;
  camera.pose.position_m = position_m;
  camera.pose.yaw_deg = yaw_deg;
  return camera;
}

inline View empty_view(const Camera& camera) {
  View view;
  view.camera = camera;
  view.rgb = RgbImage(camera.intrinsics.width_px, camera.intrinsics.height_px, 128);
  view.depth = DepthImage(camera.intrinsics.width_px, camera.intrinsics.height_px, 0.0f);
  return view;
}

// Paints box `box` of the view at depth_m in `rgb` and adds its detection.
inline void add_patch(View* view, const Box2i& box, float depth_m, const std::string& category,
                      const std::array<std::uint8_t, 3>& rgb, float confidence = 0.9f) {
  for (int y = box.y0; y < box.y1; ++y) {
    for (int x = box.x0; x < box.x1; ++x) {
      view->depth.at(x, y) = depth_m;
      for (int c = 0; c < 3; ++c) view->rgb.at(x, y, c) = rgb[c];
    }
  }
  Detection d;
  d.category = category;
  d.confidence = confidence;
  d.box = box;
  d.mask = Mask(box.width_px(), box.height_px(), 255);
  view->detections.push_back(d);
}

// A view with one centred patch of `side_px` at depth_m: an object whose
// centre is about depth_m in front of the camera.
inline View patch_view(const Vec3f& camera_m, double yaw_deg, float depth_m, const std::string& category,
                       const std::array<std::uint8_t, 3>& rgb = {200, 40, 40}, int side_px = 16) {
  View view = empty_view(level_camera(camera_m, yaw_deg));
  const int lo = (64 - side_px) / 2;
  add_patch(&view, Box2i{lo, lo, lo + side_px, lo + side_px}, depth_m, category, rgb);
  return view;
}

}  // namespace stegnav::test
