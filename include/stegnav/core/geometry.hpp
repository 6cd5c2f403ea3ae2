#pragma once
// Geometric value types and the Habitat frame convention used everywhere:
// y is up, yaw 0 looks along -z, a positive yaw turns left (counter-clockwise
// seen from above), quaternions are stored as [x, y, z, w] in files.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <vector>

namespace stegnav {

using Vec2f = Eigen::Vector2f;
using Vec3f = Eigen::Vector3f;
using Quatf = Eigen::Quaternionf;
using QuatXyzw = std::array<double, 4>;  // a rotation as files store it: [x, y, z, w]
constexpr QuatXyzw kIdentityXyzw = {0.0, 0.0, 0.0, 1.0};

constexpr double kPi = 3.14159265358979323846;
// The ground-plane coordinates (x, z) of a point (y is up).
inline Vec2f xz(const Vec3f& p) { return Vec2f(p.x(), p.z()); }

inline double deg_to_rad(double deg) { return deg * kPi / 180.0; }
inline double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

// Wraps an angle in degrees into [-180, 180).
double wrap_deg(double deg);

// Rotation about +y by yaw (radians in, quaternion out).
Quatf quat_from_yaw_deg(double yaw_deg);
// Yaw of the heading that q applies to the -z axis, in degrees in [-180, 180).
double yaw_deg_from_quat(const Quatf& q);

// File order [x, y, z, w] <-> Eigen quaternion.
Quatf quat_from_xyzw(const std::array<double, 4>& xyzw);
std::array<double, 4> quat_to_xyzw(const Quatf& q);

// Unit heading on the floor plane for a yaw: yaw 0 -> (0, 0, -1).
Vec3f heading_from_yaw_deg(double yaw_deg);

// Length (in metres) of a polyline: the sum of its 3D segment lengths.
double polyline_length_m(const std::vector<Vec3f>& points_m);

// Axis-aligned box in world metres.
struct Box3f {
  Vec3f min_m{Vec3f::Constant(1e30f)};
  Vec3f max_m{Vec3f::Constant(-1e30f)};
  bool empty() const { return (min_m.array() > max_m.array()).any(); }
  void extend(const Vec3f& p) {
    min_m = min_m.cwiseMin(p);
    max_m = max_m.cwiseMax(p);
  }
  void extend(const Box3f& b) {
    if (b.empty()) return;
    extend(b.min_m);
    extend(b.max_m);
  }
  Vec3f size_m() const { return empty() ? Vec3f::Zero() : Vec3f(max_m - min_m); }
  Vec3f center_m() const { return 0.5f * (min_m + max_m); }
};

}  // namespace stegnav
