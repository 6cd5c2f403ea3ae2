// Not run by default ("[.]"): prints the figures quoted in docs/navigation.md.
//   build-nav/test_sim "[measure]" -s            (all cores)
//   taskset -c 0 build-nav/test_sim "[measure]"  (one core)
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>

#include "nav_test_scenes.hpp"
#include "stegnav/sim/geodesic.hpp"

namespace stegnav::sim {
namespace {

using nav_test::grid_for;
using nav_test::load_via_glb;
using nav_test::open_room;

using nav_test::at;
double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A storeyed block of rooms_per_side^2 rooms of room_m x room_m, 3 m per
// storey, a 1 m doorway in the middle of every wall span, and in every room
// a table on legs, a cabinet and a finely tessellated sphere (most of the
// triangles). Closed on top.
TriangleMesh apartment_block(int rooms_per_side, float room_m, int storeys) {
  TriangleMesh mesh;
  const std::uint32_t floor = test::add_material(&mesh, "floor", Vec3f(0.6f, 0.6f, 0.6f));
  const std::uint32_t wall = test::add_material(&mesh, "wall", Vec3f(0.8f, 0.7f, 0.6f));
  const float side = rooms_per_side * room_m, t = 0.1f, door = 1.0f;
  for (int s = 0; s <= storeys; ++s) {
    const float y = 3.0f * s;
    test::add_box(&mesh, at(-t, y - t, -t), at(side + t, y, side + t), floor);  // floor / ceiling slab
    if (s == storeys) break;
    for (int line = 0; line <= rooms_per_side; ++line) {
      const float c = line * room_m;
      for (int span = 0; span < rooms_per_side; ++span) {
        const float a = span * room_m, mid = a + 0.5f * room_m;
        const bool outer = line == 0 || line == rooms_per_side;
        for (const auto& [lo, hi] : {std::pair{a, outer ? a + room_m : mid - 0.5f * door},
                                     std::pair{outer ? a + room_m : mid + 0.5f * door, a + room_m}}) {
          if (hi <= lo) continue;
          test::add_box(&mesh, at(lo, y, c - 0.5f * t), at(hi, y + 2.9f - t, c + 0.5f * t), wall);  // along x
          test::add_box(&mesh, at(c - 0.5f * t, y, lo), at(c + 0.5f * t, y + 2.9f - t, hi), wall);  // along z
        }
      }
    }
    for (int rz = 0; rz < rooms_per_side; ++rz) {
      for (int rx = 0; rx < rooms_per_side; ++rx) {
        const Vec3f o(rx * room_m, y, rz * room_m);
        test::add_box(&mesh, o + at(1.0f, 0.72f, 1.0f), o + at(2.2f, 0.75f, 1.8f), floor);  // table top
        for (float lx : {1.0f, 2.15f}) {
          for (float lz : {1.0f, 1.75f}) test::add_box(&mesh, o + at(lx, 0, lz), o + at(lx + 0.05f, 0.72f, lz + 0.05f), floor);
        }
        test::add_box(&mesh, o + at(room_m - 1.0f, 0, 0.3f), o + at(room_m - 0.4f, 1.8f, 1.5f), wall);  // cabinet
        test::add_uv_sphere(&mesh, o + at(0.5f * room_m, 0.6f, room_m - 1.5f), 0.5f, 64, 32, floor);
      }
    }
  }
  return mesh;
}

struct Timed {
  std::shared_ptr<const NavGrid> grid;
  double seconds = 0.0;
};

Timed timed_build(const RayCasterPtr& caster) {
  const auto start = std::chrono::steady_clock::now();
  auto grid = std::make_shared<const NavGrid>(NavGrid::build(*caster, {}));
  return {grid, seconds_since(start)};
}

void print_error_row(const char* what, double expected, GeodesicPlanner& planner, const Vec3f& s, const Vec3f& g) {
  const double measured = *planner.distance(s, g);
  const double grid_m = planner.distance_field(s)[planner.grid().node_at(g)];
  std::printf("| %s | %.4f | %.4f | %+.2f%% | %.4f | %+.2f%% |\n", what, expected, measured,
              100.0 * (measured / expected - 1.0), grid_m, 100.0 * (grid_m / expected - 1.0));
}

}  // namespace

TEST_CASE("nav measure: geodesic error against analytic shortest paths", "[.][measure]") {
  const double r = NavGridConfig{}.agent_radius_m;
  std::printf("| scene | analytic (m) | smoothed (m) | error | grid (m) | grid error |\n|---|---|---|---|---|---|\n");
  for (const test::LCorridorSpec& spec : {test::LCorridorSpec{}, test::LCorridorSpec{1.6f, 8.0f, 6.0f, 2.5f, 0.1f},
                                          test::LCorridorSpec{0.8f, 10.0f, 10.0f, 2.5f, 0.1f}}) {
    const auto grid = grid_for(test::make_l_corridor(spec), "corridor");
    GeodesicPlanner planner(*grid);
    const Vec3f s = test::l_corridor_start_m(spec, 0.5f), g = test::l_corridor_goal_m(spec, 0.5f);
    char what[96];
    std::snprintf(what, sizeof what, "L corridor W=%.1f A=%.0f B=%.0f", spec.width_m, spec.arm_x_m, spec.arm_z_m);
    print_error_row(what, test::l_corridor_geodesic_m(spec, s, g, r), planner, s, g);
  }
  const auto room = grid_for(open_room(10.0f, 10.0f), "open_room");
  GeodesicPlanner planner(*room);
  for (const auto& [s, g] : {std::pair{at(-4, 0, -4), at(4, 0, 4)}, std::pair{at(-4, 0, -1.657f), at(4, 0, 1.657f)},
                             std::pair{at(-4, 0, 0), at(4, 0, 0)}}) {
    char what[96];
    std::snprintf(what, sizeof what, "10 m room (%.1f, %.1f) -> (%.1f, %.1f)", s.x(), s.z(), g.x(), g.z());
    print_error_row(what, (g - s).norm(), planner, s, g);
  }
}

TEST_CASE("nav measure: nav-grid build and query times", "[.][measure]") {
  const RayCasterPtr room = load_via_glb(open_room(10.0f, 10.0f), "room10");
  const Timed room_build = timed_build(room);
  std::printf("10 m x 10 m room: %zu triangles, %d x %d columns, %zu nodes, build %.3f s\n",
              room->scene().mesh.triangle_count(), room_build.grid->columns_x(), room_build.grid->columns_z(),
              room_build.grid->node_count(), room_build.seconds);

  const RayCasterPtr block = load_via_glb(apartment_block(6, 6.0f, 2), "block");
  const Timed block_build = timed_build(block);
  std::printf("apartment block 36 m x 36 m, 2 storeys: %zu triangles, %d x %d columns, %zu nodes, %d islands, "
              "build %.3f s\n",
              block->scene().mesh.triangle_count(), block_build.grid->columns_x(), block_build.grid->columns_z(),
              block_build.grid->node_count(), block_build.grid->island_count(), block_build.seconds);

  // queries across the block's ground floor, corner room to corner room
  GeodesicPlanner planner(*block_build.grid);
  const Vec3f from = at(1.5f, 0, 3.0f), to = at(33.0f, 0, 32.0f);
  auto start = std::chrono::steady_clock::now();
  const std::optional<double> d = planner.distance(from, to);
  const double query_s = seconds_since(start);
  start = std::chrono::steady_clock::now();
  const std::vector<float> field = planner.distance_field(from);
  const double field_s = seconds_since(start);
  std::printf("block query corner to corner: %.3f m in %.4f s; full distance field %.4f s\n", d.value_or(-1.0),
              query_s, field_s);
  CHECK(d);
}

}  // namespace stegnav::sim
