#include "stegnav/core/geometry.hpp"

#include <cmath>

namespace stegnav {

double wrap_deg(double deg) {
  double wrapped = std::fmod(deg + 180.0, 360.0);
  if (wrapped < 0) wrapped += 360.0;
  return wrapped - 180.0;
}

Quatf quat_from_yaw_deg(double yaw_deg) {
  const double half = 0.5 * deg_to_rad(yaw_deg);
  return Quatf(static_cast<float>(std::cos(half)), 0.0f, static_cast<float>(std::sin(half)), 0.0f);
}

double yaw_deg_from_quat(const Quatf& q) {
  const Vec3f forward = q.normalized() * Vec3f(0.0f, 0.0f, -1.0f);
  // heading (-sin yaw, 0, -cos yaw)
  return wrap_deg(rad_to_deg(std::atan2(-forward.x(), -forward.z())));
}

Quatf quat_from_xyzw(const std::array<double, 4>& xyzw) {
  return Quatf(static_cast<float>(xyzw[3]), static_cast<float>(xyzw[0]),
               static_cast<float>(xyzw[1]), static_cast<float>(xyzw[2]));
}

std::array<double, 4> quat_to_xyzw(const Quatf& q) { return {q.x(), q.y(), q.z(), q.w()}; }

Vec3f heading_from_yaw_deg(double yaw_deg) {
  const double yaw = deg_to_rad(yaw_deg);
  return Vec3f(static_cast<float>(-std::sin(yaw)), 0.0f, static_cast<float>(-std::cos(yaw)));
}

double polyline_length_m(const std::vector<Vec3f>& points_m) {
  double total = 0.0;
  for (size_t i = 1; i < points_m.size(); ++i) total += (points_m[i] - points_m[i - 1]).cast<double>().norm();
  return total;
}

}  // namespace stegnav
