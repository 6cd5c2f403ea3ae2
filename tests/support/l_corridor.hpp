#pragma once
// An L-shaped corridor with a known shortest path, for geodesic tests.
// (Included by support/mesh_builders.hpp.)
//
// Seen from above (x right, z down the page), W = width, A = arm_x, B = arm_z:
//
//   z=0  +------------------------------+        arm X: x in [0, A], z in [0, W]
//        | S                            |        arm Z: x in [A - W, A], z in [0, B]
//   z=W  +---------------------C        |        C = (A - W, W): the inner corner
//                              |        |        S, G: the arm ends' centres
//                              |   G    |
//   z=B                        +--------+
//        x=0                 x=A-W     x=A
//
// Every wall is a box of height height_m and thickness wall_thickness_m
// outside the free space; the floor (top at y = 0) is a slab under the whole
// L, walls included. No ceiling.
#include "stegnav/core/mesh.hpp"

namespace stegnav::test {

struct LCorridorSpec {
  float width_m = 1.0f;           // free width of both arms (in metres)
  float arm_x_m = 4.0f;           // length of the arm along x, outer wall (in metres)
  float arm_z_m = 3.0f;           // length of the arm along z, outer wall (in metres)
  float height_m = 2.5f;          // wall height (in metres)
  float wall_thickness_m = 0.1f;  // wall and floor slab thickness (in metres)
};

// Material indices of the corridor mesh.
constexpr std::uint32_t kCorridorFloorMaterial = 0;
constexpr std::uint32_t kCorridorWallMaterial = 1;

// 2 floor boxes + 6 wall boxes = 96 triangles.
TriangleMesh make_l_corridor(const LCorridorSpec& spec);

// The centre line of each arm, end_clearance_m from its end wall, at y = 0:
// S = (end_clearance, 0, W / 2) and G = (A - W / 2, 0, B - end_clearance).
Vec3f l_corridor_start_m(const LCorridorSpec& spec, float end_clearance_m);
Vec3f l_corridor_goal_m(const LCorridorSpec& spec, float end_clearance_m);

// The length (in metres, in the x-z plane) of the shortest path from start in
// arm X to goal in arm Z (beyond the corner square: goal.z > W) for a disc of
// radius r that keeps r from every wall. With d1 = |S - C|, d2 = |G - C| and
// phi the angle at C from C->S to C->G measured around the free side of the
// corner (the side away from the walls' inner block):
//   theta  = phi - acos(r / d1) - acos(r / d2)
//   length = sqrt(d1^2 - r^2) + sqrt(d2^2 - r^2) + r * theta   when theta > 0
//   length = |S - G|                                           otherwise
// i.e. straight to the tangent of the circle of radius r around C, along that
// arc, then straight to G (for r = 0: d1 + d2). Throws stegnav::Error when
// start or goal is not at least r from the walls in its arm.
double l_corridor_geodesic_m(const LCorridorSpec& spec, const Vec3f& start_m, const Vec3f& goal_m,
                             double agent_radius_m);

}  // namespace stegnav::test
