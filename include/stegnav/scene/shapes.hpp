#pragma once
// Closed primitive solids appended to a TriangleMesh, for built-in furniture
// and house parts. Every face is single-sided, wound counter-clockwise seen
// from outside. When the mesh carries UVs or vertex colours, new vertices get
// uv (0, 0) and white, so the per-vertex arrays stay consistent.
#include <cstdint>
#include <string>

#include "stegnav/core/mesh.hpp"

namespace stegnav::scene {

enum class Axis { x = 0, y = 1, z = 2 };

// Appends an untextured material and returns its index.
std::uint32_t append_material(TriangleMesh* mesh, const std::string& name, const Vec3f& base_color);

// An axis-aligned box from min_m to max_m: 12 triangles, 4 vertices a face.
void append_box(TriangleMesh* mesh, const Vec3f& min_m, const Vec3f& max_m, std::uint32_t material);

// A capped frustum (a cylinder when the radii are equal, a cone when one is
// 0) along `axis`: its bottom disc is centred on base_center_m, its top disc
// length_m further along +axis. `segments` (>= 3) sides; segment 0 starts at
// angle 0, so with a multiple of 4 the bounds are exactly +-radius across.
void append_frustum(TriangleMesh* mesh, const Vec3f& base_center_m, Axis axis, float bottom_radius_m,
                    float top_radius_m, float length_m, int segments, std::uint32_t material);
void append_cylinder(TriangleMesh* mesh, const Vec3f& base_center_m, Axis axis, float radius_m,
                     float length_m, int segments, std::uint32_t material);

// An axis-aligned ellipsoid with semi-axes radii_m, as a UV sphere of
// `slices` (>= 3, a multiple of 4 for exact bounds) around y and `stacks`
// (>= 2, even for exact bounds) from pole to pole.
void append_ellipsoid(TriangleMesh* mesh, const Vec3f& center_m, const Vec3f& radii_m, int slices,
                      int stacks, std::uint32_t material);

}  // namespace stegnav::scene
