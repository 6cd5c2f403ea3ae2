#include "stegnav/core/camera.hpp"

#include <cmath>

#include "stegnav/core/error.hpp"

namespace stegnav {

double CameraIntrinsics::focal_px() const {
  return 0.5 * width_px / std::tan(0.5 * deg_to_rad(hfov_deg));
}

void CameraIntrinsics::validate() const {
  if (width_px <= 0 || width_px > 16384) {
    throw Error(cat("camera.width = ", width_px, ": must be in [1, 16384]"));
  }
  if (height_px <= 0 || height_px > 16384) {
    throw Error(cat("camera.height = ", height_px, ": must be in [1, 16384]"));
  }
  if (!(hfov_deg > 0.0 && hfov_deg < 180.0)) {
    throw Error(cat("camera.hfov_deg = ", hfov_deg, ": must be in (0, 180)"));
  }
}

Eigen::Matrix3f Camera::R_world_camera() const {
  const Eigen::AngleAxisf yaw(static_cast<float>(deg_to_rad(pose.yaw_deg)), Vec3f::UnitY());
  const Eigen::AngleAxisf pitch(static_cast<float>(deg_to_rad(pose.pitch_deg)), Vec3f::UnitX());
  return (yaw * pitch).toRotationMatrix();
}

Vec3f Camera::forward_world() const { return R_world_camera() * Vec3f(0.0f, 0.0f, -1.0f); }

Vec3f Camera::ray_camera(double x_px, double y_px) const {
  const double f = intrinsics.focal_px();
  const double cx = 0.5 * intrinsics.width_px;
  const double cy = 0.5 * intrinsics.height_px;
  return Vec3f(static_cast<float>((x_px + 0.5 - cx) / f),
               static_cast<float>(-(y_px + 0.5 - cy) / f), -1.0f);
}

}  // namespace stegnav
