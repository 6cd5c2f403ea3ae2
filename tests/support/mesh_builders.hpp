#pragma once
// Small scenes written in code, for tests and benchmarks. All in Habitat
// coordinates: y up, metres; floors are at y = 0 so an agent stands at y = 0.
// Every face is single-sided with its front (counter-clockwise winding) facing
// out of the solid it bounds, so rays from inside a room hit front faces.
#include <array>
#include <cstdint>
#include <string>

#include "stegnav/core/mesh.hpp"
#include "support/l_corridor.hpp"

namespace stegnav::test {

// Appends a material without texture and returns its index.
std::uint32_t add_material(TriangleMesh* mesh, const std::string& name, const Vec3f& base_color);

// Appends the quad p0 p1 p2 p3 as triangles (p0 p1 p2) and (p0 p2 p3). The
// corners go counter-clockwise seen from the front, so the normal is
// (p1 - p0) x (p2 - p0). When the mesh carries UVs (non-empty), the corners get
// p0 (0, 1), p1 (1, 1), p2 (1, 0), p3 (0, 0): seen from the front, p0 is the
// image's bottom-left (glTF convention, v = 0 is the top row). When it carries
// colours, the new vertices are white.
void add_quad(TriangleMesh* mesh, const Vec3f& p0, const Vec3f& p1, const Vec3f& p2,
              const Vec3f& p3, std::uint32_t material);

// Appends an axis-aligned box: 12 outward-facing triangles, 4 vertices per
// face (24 in all) so that each face keeps its own flat normal: the scene
// stage's append_box (its new vertices get zero UVs).
void add_box(TriangleMesh* mesh, const Vec3f& min_m, const Vec3f& max_m, std::uint32_t material);

// Appends a UV sphere of `slices` (>= 3) around y and `stacks` (>= 2) from
// pole to pole: slices * (2 * stacks - 2) outward-facing triangles.
void add_uv_sphere(TriangleMesh* mesh, const Vec3f& center_m, float radius_m, int slices,
                   int stacks, std::uint32_t material);

// A horizontal plane at height y_m facing +y, covering [min, max] in x and z,
// split into cells x cells squares (2 * cells^2 triangles), material "floor".
TriangleMesh make_plane(const Vec2f& min_xz_m, const Vec2f& max_xz_m, float y_m, int cells = 1);

enum class Ceiling { none, closed };

// Material indices of make_room's mesh (the ceiling's only with Ceiling::closed).
constexpr std::uint32_t kRoomFloorMaterial = 0;
constexpr std::uint32_t kRoomWallMaterial = 1;
constexpr std::uint32_t kRoomCeilingMaterial = 2;

// A closed box room, centred on the origin: the free interior is
// x in [-width_x/2, width_x/2], z in [-depth_z/2, depth_z/2], y in [0, height].
// Floor, walls and ceiling are boxes of the given thickness outside the
// interior (the floor slab spans y in [-thickness, 0]): 12 triangles each, so
// 72 triangles with a ceiling, 60 without.
TriangleMesh make_room(float width_x_m, float depth_z_m, float height_m, float wall_thickness_m,
                       Ceiling ceiling = Ceiling::closed);

// The 2 x 2 texture of make_textured_quad: four cells of distinct colours, so
// that a flipped u or v shows. kChecker[row][column], row 0 at the image's top.
constexpr std::array<std::array<std::array<std::uint8_t, 3>, 2>, 2> kChecker = {{
    {{{255, 0, 0}, {0, 255, 0}}},     // top: red, green
    {{{0, 0, 255}, {255, 255, 255}}},  // bottom: blue, white
}};
// The texture image: 2 x 2 cells of cell_px x cell_px pixels each.
RgbImage make_checker_image(int cell_px);

// Corner k (0, 1, 2) of triangle t.
Vec3f triangle_corner(const TriangleMesh& mesh, size_t t, int k);

// Signed volume of a closed mesh (positive when its faces wind outwards).
double signed_volume(const TriangleMesh& mesh);

// A square of side size_m in the plane z = center.z, facing +z (towards a
// camera at larger z looking along -z, i.e. yaw 0), with UVs so that the
// checker image appears upright: its top-left cell (red) at the quad's
// corner (-x, +y). One material "checker" (base colour white) whose texture 0
// is make_checker_image(cell_px). 4 vertices, 2 triangles.
TriangleMesh make_textured_quad(float size_m = 1.0f, const Vec3f& center_m = Vec3f::Zero(),
                                int cell_px = 8);

// A closed 8 m x 8 m x 3 m room (make_room) holding a 4 x 4 grid of UV
// spheres (radius 0.5 m, centres at x, z in {-3, -1, 1, 3}, y = 0.6), finely
// enough tessellated that the mesh has at least min_triangles triangles (and
// not much more: the spheres' tessellation is the smallest that suffices).
// Deterministic: the same request always gives the same mesh.
TriangleMesh make_tessellated_scene(size_t min_triangles);

}  // namespace stegnav::test
