#include "support/l_corridor.hpp"

#include <cmath>

#include "stegnav/core/error.hpp"
#include "support/mesh_builders.hpp"

namespace stegnav::test {
namespace {

// A box spanning [x0, x1] x [z0, z1] from y0 to y1.
void add_footprint_box(TriangleMesh* mesh, float x0, float x1, float z0, float z1, float y0,
                       float y1, std::uint32_t material) {
  add_box(mesh, Vec3f(x0, y0, z0), Vec3f(x1, y1, z1), material);
}

// Inclusive, with a little slack for float inputs such as 0.8f.
bool within(double value, double low, double high) {
  constexpr double kSlack = 1e-6;
  return value >= low - kSlack && value <= high + kSlack;
}

}  // namespace

TriangleMesh make_l_corridor(const LCorridorSpec& spec) {
  const float w = spec.width_m, a = spec.arm_x_m, b = spec.arm_z_m;
  const float h = spec.height_m, t = spec.wall_thickness_m, cx = a - w;
  if (!(w > 0.0f && a > w && b > w && h > 0.0f && t > 0.0f)) {
    throw Error(cat("L corridor: need width > 0, arm_x > width, arm_z > width, height > 0 and "
                    "thickness > 0; width = ", w, ", arm_x = ", a, ", arm_z = ", b));
  }
  TriangleMesh mesh;
  add_material(&mesh, "floor", Vec3f(0.6f, 0.6f, 0.6f));
  add_material(&mesh, "wall", Vec3f(0.8f, 0.7f, 0.6f));
  // floor slabs: arm X with the corner square, then the rest of arm Z
  add_footprint_box(&mesh, -t, a + t, -t, w + t, -t, 0.0f, kCorridorFloorMaterial);
  add_footprint_box(&mesh, cx - t, a + t, w + t, b + t, -t, 0.0f, kCorridorFloorMaterial);
  // outer walls: along z = 0, along x = A, and the two end walls
  add_footprint_box(&mesh, -t, a + t, -t, 0.0f, 0.0f, h, kCorridorWallMaterial);
  add_footprint_box(&mesh, a, a + t, 0.0f, b + t, 0.0f, h, kCorridorWallMaterial);
  add_footprint_box(&mesh, -t, 0.0f, 0.0f, w + t, 0.0f, h, kCorridorWallMaterial);
  add_footprint_box(&mesh, cx - t, a, b, b + t, 0.0f, h, kCorridorWallMaterial);
  // inner walls meeting at the corner C = (A - W, W)
  add_footprint_box(&mesh, 0.0f, cx, w, w + t, 0.0f, h, kCorridorWallMaterial);
  add_footprint_box(&mesh, cx - t, cx, w + t, b, 0.0f, h, kCorridorWallMaterial);
  return mesh;
}

Vec3f l_corridor_start_m(const LCorridorSpec& spec, float end_clearance_m) {
  return Vec3f(end_clearance_m, 0.0f, 0.5f * spec.width_m);
}

Vec3f l_corridor_goal_m(const LCorridorSpec& spec, float end_clearance_m) {
  return Vec3f(spec.arm_x_m - 0.5f * spec.width_m, 0.0f, spec.arm_z_m - end_clearance_m);
}

double l_corridor_geodesic_m(const LCorridorSpec& spec, const Vec3f& start_m, const Vec3f& goal_m,
                             double agent_radius_m) {
  const double w = spec.width_m, a = spec.arm_x_m, b = spec.arm_z_m, r = agent_radius_m;
  const double cx = a - w, cz = w;
  // where the formula holds: start in arm X, goal in arm Z past the corner square
  if (!(r >= 0.0 && 2.0 * r < w)) throw Error(cat("L corridor: agent radius ", r, " does not fit"));
  if (!within(start_m.x(), r, a - r) || !within(start_m.z(), r, w - r) || !(start_m.z() < cz)) {
    throw Error(cat("L corridor: start (", start_m.x(), ", ", start_m.z(), ") is not in arm X"));
  }
  if (!within(goal_m.x(), cx + r, a - r) || !(goal_m.z() > cz) || !within(goal_m.z(), cz, b - r)) {
    throw Error(cat("L corridor: goal (", goal_m.x(), ", ", goal_m.z(), ") is not in arm Z"));
  }
  // angles in the x-z plane, atan2(z, x); the walls' block covers (90, 180) degrees around C
  const double ux = start_m.x() - cx, uz = start_m.z() - cz;
  const double vx = goal_m.x() - cx, vz = goal_m.z() - cz;
  const double d1 = std::hypot(ux, uz), d2 = std::hypot(vx, vz);
  double phi = std::atan2(vz, vx) - std::atan2(uz, ux);
  while (phi < 0.0) phi += 2.0 * kPi;
  // the free side is the increasing-angle way from C->S to C->G
  const double theta = phi - std::acos(r / d1) - std::acos(r / d2);
  if (theta <= 0.0) return std::hypot(vx - ux, vz - uz);
  return std::sqrt(d1 * d1 - r * r) + std::sqrt(d2 * d2 - r * r) + r * theta;
}

}  // namespace stegnav::test
