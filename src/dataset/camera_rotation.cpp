#include "stegnav/dataset/camera_rotation.hpp"

#include <algorithm>
#include <cmath>

namespace stegnav::dataset {

QuatXyzw camera_rotation_xyzw(double yaw_deg, double pitch_deg) {
  const Eigen::AngleAxisd yaw(deg_to_rad(yaw_deg), Eigen::Vector3d::UnitY());
  const Eigen::AngleAxisd pitch(deg_to_rad(pitch_deg), Eigen::Vector3d::UnitX());
  const Eigen::Quaterniond q(yaw * pitch);
  return {q.x(), q.y(), q.z(), q.w()};
}

CameraPose camera_pose_of(const Vec3f& position_m, const QuatXyzw& rotation_xyzw) {
  const Eigen::Quaterniond q(rotation_xyzw[3], rotation_xyzw[0], rotation_xyzw[1], rotation_xyzw[2]);
  const Eigen::Vector3d forward = q.normalized() * Eigen::Vector3d(0.0, 0.0, -1.0);
  CameraPose pose;
  pose.position_m = position_m;
  pose.yaw_deg = wrap_deg(rad_to_deg(std::atan2(-forward.x(), -forward.z())));
  pose.pitch_deg = rad_to_deg(std::asin(std::clamp(forward.y(), -1.0, 1.0)));
  return pose;
}

double yaw_towards_deg(const Vec3f& from_m, const Vec3f& to_m) {
  const Vec3f d = to_m - from_m;
  return wrap_deg(rad_to_deg(std::atan2(-d.x(), -d.z())));
}

double pitch_towards_deg(const Vec3f& from_m, const Vec3f& to_m) {
  const Vec3f d = to_m - from_m;
  const double flat = std::hypot(d.x(), d.z());
  return rad_to_deg(std::atan2(d.y(), flat));
}

}  // namespace stegnav::dataset
