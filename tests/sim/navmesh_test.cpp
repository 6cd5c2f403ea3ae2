// The Recast/Detour navmesh against geodesics known in closed form, on meshes
// the tests write: an L corridor, two storeys joined by stairs, solids and
// mid-air points; and habitat-sim's .navmesh files written and read back.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <string>

#include "nav_test_scenes.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/sim/navmesh.hpp"
#include "support/eval_runs.hpp"
#include "support/mesh_builders.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::sim {
namespace {

using Catch::Matchers::Contains;

using nav_test::kStairBottom_x_m;
using nav_test::kStairTop_x_m;
using nav_test::kStoreyHeight_m;
using nav_test::two_storeys;

std::shared_ptr<const NavMesh> bake(const TriangleMesh& mesh, NavMeshSettings settings = {}) {
  return NavMesh::bake(mesh, settings, "test scene");
}

TEST_CASE("navmesh: the defaults are habitat-sim's NavMeshSettings::setDefaults", "[sim][navmesh]") {
  const NavMeshSettings s;
  CHECK(s.cell_size_m == 0.05);
  CHECK(s.cell_height_m == 0.2);
  CHECK(s.agent_height_m == 1.5);
  CHECK(s.agent_radius_m == 0.1);
  CHECK(s.agent_max_climb_m == 0.2);
  CHECK(s.agent_max_slope_deg == 45.0);
  CHECK(s.region_min_size == 20.0);
  CHECK(s.region_merge_size == 20.0);
  CHECK(s.edge_max_len_m == 12.0);
  CHECK(s.edge_max_error == 1.3);
  CHECK(s.verts_per_poly == 6.0);
  CHECK(s.detail_sample_dist == 6.0);
  CHECK(s.detail_sample_max_error == 1.0);
  CHECK((s.filter_low_hanging_obstacles && s.filter_ledge_spans && s.filter_walkable_low_height_spans));
  NavMeshSettings bad;
  bad.verts_per_poly = 7;
  CHECK_THROWS_WITH(bad.validate(), Contains("navmesh.verts_per_poly = 7: must be in [3, 6]"));
}

TEST_CASE("navmesh: an L corridor's geodesic is the analytic shortest path of a 0.1 m disc", "[sim][navmesh]") {
  const test::LCorridorSpec spec;
  const auto navmesh = bake(test::make_l_corridor(spec));
  NavMeshQuery query(navmesh);
  const Vec3f start = test::l_corridor_start_m(spec, 0.4f);
  const Vec3f goal = test::l_corridor_goal_m(spec, 0.4f);
  const std::optional<double> d = query.distance(start, goal);
  REQUIRE(d.has_value());
  // Recast erodes by ceil(0.1 / 0.05) = 2 cells and simplifies the walls'
  // contours within 1.3 cells: the corner may sit up to ~7 cm off
  const double analytic = test::l_corridor_geodesic_m(spec, start, goal, 0.1);
  CHECK(*d == Approx(analytic).margin(0.08));
  CHECK(*d > (goal - start).norm() + 0.3);  // around the corner, not through the wall
  // symmetric, and the path's points start and end at the ends
  CHECK(*query.distance(goal, start) == Approx(*d).margin(1e-3));
  const std::vector<Vec3f> path = query.shortest_path(start, goal);
  REQUIRE(path.size() >= 3);
  CHECK((path.front() - start).norm() < 0.05f);
  CHECK((path.back() - goal).norm() < 0.05f);
  CHECK(navmesh->islands().size() == 1);
}

TEST_CASE("navmesh: the stairs join the storeys and the geodesic includes the climb", "[sim][navmesh]") {
  const auto navmesh = bake(two_storeys());
  NavMeshQuery query(navmesh);
  // the foot of the stairs to the landing, straight up the flight
  const Vec3f foot(kStairBottom_x_m + 1.0f, 0.0f, 0.6f);
  const Vec3f landing(kStairTop_x_m - 1.0f, kStoreyHeight_m, 0.6f);
  const std::optional<double> up = query.distance(foot, landing);
  REQUIRE(up.has_value());
  const double flat = foot.x() - landing.x();  // 7.4 m along x
  CHECK(*up > flat + 0.3);                      // the 2.7 m climb counts
  CHECK(*up == Approx(std::sqrt(flat * flat + 2.7 * 2.7)).margin(0.15));
  CHECK(query.island_of(foot) == query.island_of(landing));
  CHECK(navmesh->islands().size() == 1);

  // a point straight above another is reached only by the stairs: out to
  // their foot at x = 8.4 and back
  const Vec3f below(1.5f, 0.0f, 2.5f);
  const Vec3f above(1.5f, kStoreyHeight_m, 2.5f);
  REQUIRE(query.is_navigable(below));
  REQUIRE(query.is_navigable(above));
  const std::optional<double> d = query.distance(below, above);
  REQUIRE(d.has_value());
  CHECK(*d > 2.0 * (kStairBottom_x_m - 1.5 - 0.5));
  CHECK(*d < 2.0 * (kStairBottom_x_m - 1.5) + 4.0);
  // each end snaps to its own storey (the surface lies up to a cell height,
  // 0.2 m, above the floor: Recast's voxel tops, as in habitat-sim's navmeshes)
  CHECK(query.snap_point(below)->y() == Approx(0.0).margin(0.21));
  CHECK(query.snap_point(above)->y() == Approx(kStoreyHeight_m).margin(0.21));
}

TEST_CASE("navmesh: points inside solids and in mid-air are not navigable", "[sim][navmesh]") {
  const auto navmesh = bake(two_storeys());
  NavMeshQuery query(navmesh);
  CHECK(query.is_navigable(Vec3f(6.0f, 0.0f, 3.0f)));
  CHECK_FALSE(query.is_navigable(Vec3f(10.5f, 0.5f, 3.0f)));  // inside the cube
  CHECK_FALSE(query.is_navigable(Vec3f(10.5f, 1.0f, 3.0f)));  // on its top: 0.64 m² left after erosion, under 1 m²
  CHECK_FALSE(query.is_navigable(Vec3f(6.0f, 1.2f, 3.0f)));   // mid-air above the floor
  CHECK_FALSE(query.is_navigable(Vec3f(6.0f, 0.3f, 0.6f)));   // inside a stair block
  CHECK_FALSE(query.is_navigable(Vec3f(30.0f, 0.0f, 3.0f)));  // beyond the scene
  CHECK_FALSE(query.distance(Vec3f(6.0f, 0.0f, 3.0f), Vec3f(30.0f, 0.0f, 3.0f)).has_value());
}

TEST_CASE("navmesh: two rooms apart are two islands; sampling stays on the one asked", "[sim][navmesh]") {
  TriangleMesh mesh = test::make_room(4.0f, 4.0f, 2.5f, 0.1f, test::Ceiling::none);
  TriangleMesh small = test::make_room(2.0f, 2.0f, 2.5f, 0.1f, test::Ceiling::none);
  for (Vec3f& p : small.positions_m) p += Vec3f(10.0f, 0.0f, 0.0f);
  mesh.append(small);
  const auto navmesh = bake(mesh);
  REQUIRE(navmesh->islands().size() == 2);
  CHECK(navmesh->islands()[0].area_m2 > navmesh->islands()[1].area_m2);  // largest first
  CHECK(navmesh->islands()[0].area_m2 == Approx(3.8 * 3.8).epsilon(0.1));
  NavMeshQuery query(navmesh);
  CHECK_FALSE(query.distance(Vec3f(0, 0, 0), Vec3f(10, 0, 0)).has_value());
  std::mt19937_64 random(7);
  for (int i = 0; i < 50; ++i) {
    const std::optional<Vec3f> p = query.random_point(&random, 1);
    REQUIRE(p.has_value());
    CHECK(p->x() > 8.0f);
    CHECK(query.island_of(*p) == 1);
    CHECK(query.is_navigable(*p));
  }
  // seeded: the same seed draws the same points
  std::mt19937_64 a(3), b(3);
  CHECK(query.random_point(&a)->isApprox(*query.random_point(&b)));
}

TEST_CASE("navmesh: a step into a wall slides along it, or stops without sliding", "[sim][navmesh]") {
  const auto navmesh = bake(test::make_room(4.0f, 4.0f, 2.5f, 0.1f, test::Ceiling::none));
  NavMeshQuery query(navmesh);
  // the free floor ends ~0.1 m from the wall at x = 2; a diagonal step through it
  const Vec3f start(1.7f, 0.0f, 0.0f);
  const Vec3f end(2.2f, 0.0f, 0.5f);
  const NavStep slide = query.try_step(start, end, true);
  const NavStep stop = query.try_step(start, end, false);
  CHECK(slide.collided);
  CHECK(stop.collided);
  CHECK(slide.position_m.x() < 1.95f);
  CHECK(slide.position_m.z() > 0.4f);                        // slid along z
  CHECK(stop.position_m.z() < 0.3f);                         // stopped where it met the wall
  CHECK(stop.position_m.x() - start.x() == Approx(stop.position_m.z() - start.z()).margin(0.02));  // on the segment
  // from where it stopped, at the wall, a step away from the wall (back,
  // and along it turned away) is free: the wall behind it does not count
  for (const Vec3f& away : {Vec3f(-0.25f, 0, 0), Vec3f(-0.2f, 0, -0.15f), Vec3f(-0.05f, 0, 0.2f)}) {
    const NavStep back = query.try_step(stop.position_m, stop.position_m + away, false);
    INFO("away (" << away.x() << ", " << away.z() << ")");
    CHECK_FALSE(back.collided);
    CHECK((back.position_m - stop.position_m).norm() == Approx(away.norm()).margin(0.21));
    CHECK(std::hypot(back.position_m.x() - stop.position_m.x() - away.x(),
                     back.position_m.z() - stop.position_m.z() - away.z()) < 1e-3);
  }
  // a body standing right on the wall's edge (where a sliding step leaves
  // it) walks away from the wall freely too
  const NavStep on_edge = query.try_step(Vec3f(1.5f, 0, 0.2f), Vec3f(2.5f, 0, 0.2f), true);
  REQUIRE(on_edge.collided);
  for (const Vec3f& away : {Vec3f(-0.25f, 0, 0), Vec3f(-0.2f, 0, 0.15f)}) {
    const NavStep back = query.try_step(on_edge.position_m, on_edge.position_m + away, false);
    INFO("from the edge, away (" << away.x() << ", " << away.z() << ")");
    CHECK_FALSE(back.collided);
    CHECK(std::hypot(back.position_m.x() - on_edge.position_m.x() - away.x(),
                     back.position_m.z() - on_edge.position_m.z() - away.z()) < 1e-3);
  }
  // and once more into the wall: no move, a collision
  const NavStep again = query.try_step(stop.position_m, stop.position_m + Vec3f(0.25f, 0, 0.25f), false);
  CHECK(again.collided);
  CHECK((again.position_m - stop.position_m).norm() < 2e-3f);
  const NavStep free_step = query.try_step(Vec3f(0, 0, 0), Vec3f(0.25f, 0, 0), false);
  CHECK_FALSE(free_step.collided);
  CHECK(free_step.position_m.x() == Approx(0.25f).margin(1e-3));
  CHECK(free_step.position_m.z() == Approx(0.0f).margin(1e-3));
  CHECK(free_step.position_m.y() == Approx(0.0f).margin(0.21));  // on the surface
}

TEST_CASE("navmesh: the nearest of many ends, snapped once or on every call, and ends that snap nowhere skipped",
          "[sim][navmesh]") {
  const auto navmesh = bake(two_storeys());
  NavMeshQuery query(navmesh);
  std::mt19937_64 random(7);
  std::vector<Vec3f> ends;
  for (int i = 0; i < 30; ++i) ends.push_back(*query.random_point(&random));
  ends.push_back(Vec3f(100.0f, 0.0f, 100.0f));  // snaps nowhere
  const NavEnds snapped = query.snap_ends(ends);
  CHECK(snapped.refs.back() == 0);
  CHECK(snapped.islands.back() == -1);
  for (int i = 0; i < 50; ++i) {
    const Vec3f from = *query.random_point(&random);
    size_t a = 99, b = 99;
    const std::optional<double> each_call = query.distance_to_nearest(from, ends, &a);
    const std::optional<double> once = query.distance_to_nearest(from, snapped, &b);
    REQUIRE(each_call.has_value() == once.has_value());
    if (!each_call) continue;
    CHECK(*once == Approx(*each_call).margin(1e-9));
    CHECK(a == b);
    // and it is the least of the single distances
    double least = HUGE_VAL;
    for (const Vec3f& end : ends) least = std::min(least, query.distance(from, end).value_or(HUGE_VAL));
    CHECK(*once == Approx(least).margin(1e-6));
  }
}

TEST_CASE("navmesh: a written .navmesh reads back with identical geodesics on 100 seeded pairs", "[sim][navmesh]") {
  const test::TempDir dir("stegnav-navmesh");
  NavMeshSettings settings;
  settings.agent_radius_m = 0.17;  // GOAT-Bench's agent
  settings.agent_height_m = 1.41;
  const auto baked = bake(two_storeys(), settings);
  baked->save(dir.path("scene.navmesh"));
  const auto loaded = NavMesh::load(dir.path("scene.navmesh"));
  CHECK(loaded->settings() == settings);
  CHECK(loaded->polygon_count() == baked->polygon_count());
  CHECK(loaded->islands().size() == baked->islands().size());
  NavMeshQuery a(baked), b(loaded);
  std::mt19937_64 random(100);
  int reachable = 0;
  for (int i = 0; i < 100; ++i) {
    const Vec3f from = *a.random_point(&random);
    const Vec3f to = *a.random_point(&random);
    const std::optional<double> da = a.distance(from, to);
    const std::optional<double> db = b.distance(from, to);
    REQUIRE(da.has_value() == db.has_value());
    if (da) {
      ++reachable;
      CHECK(*da == *db);
    }
  }
  CHECK(reachable == 100);
  // written twice, the same bytes
  baked->save(dir.path("again.navmesh"));
  CHECK(test::read_text(dir.path("scene.navmesh")) == test::read_text(dir.path("again.navmesh")));
}

TEST_CASE("navmesh: a missing, foreign, truncated or corrupt .navmesh is one error naming it", "[sim][navmesh]") {
  const test::TempDir dir("stegnav-navmesh-bad");
  bake(two_storeys())->save(dir.path("good.navmesh"));
  const std::string good = test::read_text(dir.path("good.navmesh"));
  REQUIRE(good.size() > 200);
  const auto write = [&](const std::string& name, const std::string& bytes) {
    test::write_text(dir.path(name), bytes);
    return dir.path(name);
  };
  CHECK_THROWS_WITH(NavMesh::load(dir.path("none.navmesh")), Contains("none.navmesh: cannot open"));
  std::string magic = good;
  magic[0] = 'X';
  CHECK_THROWS_WITH(NavMesh::load(write("magic.navmesh", magic)), Contains("magic.navmesh: not a habitat-sim navmesh"));
  std::string version = good;
  version[4] = 3;
  CHECK_THROWS_WITH(NavMesh::load(write("version.navmesh", version)), Contains("navmesh version 3"));
  CHECK_THROWS_WITH(NavMesh::load(write("short.navmesh", good.substr(0, 20))), Contains("truncated navmesh: the header"));
  CHECK_THROWS_WITH(NavMesh::load(write("tile.navmesh", good.substr(0, good.size() - 100))),
                    Contains("truncated navmesh: a tile's data"));
  // the tile's own magic: after the 40-byte header, 56 bytes of settings and the 8-byte tile header
  std::string tile_magic = good;
  tile_magic[40 + 56 + 8] = 'Z';
  CHECK_THROWS_WITH(NavMesh::load(write("dnav.navmesh", tile_magic)), Contains("tile 0: not Detour tile data"));
  // a polygon count larger than the tile holds
  std::string counts = good;
  const int polys = 1 << 20;
  std::memcpy(&counts[40 + 56 + 8 + 24], &polys, sizeof(polys));
  CHECK_THROWS_WITH(NavMesh::load(write("counts.navmesh", counts)), Contains("its header's counts need"));
  CHECK_THROWS_WITH(NavMesh::load(write("text.navmesh", "not a navmesh at all, just some text here......")),
                    Contains("not a habitat-sim navmesh"));
  // no links (Detour's addTile would write before its link array)
  std::string links = good;
  const int zero = 0;
  std::memcpy(&links[40 + 56 + 8 + 32], &zero, sizeof(zero));
  CHECK_THROWS_WITH(NavMesh::load(write("links.navmesh", links)), Contains("tile 0: no links for"));
  // more polygon-id bits than a 32-bit reference holds beside Detour's salt
  std::string bits = good;
  const int polys_max = 1 << 23;
  std::memcpy(&bits[36], &polys_max, sizeof(polys_max));
  CHECK_THROWS_WITH(NavMesh::load(write("bits.navmesh", bits)), Contains("navmesh parameters out of range"));
  // a coordinate that is not a number (Detour's string pulling would not end)
  std::string nan = good;
  const float not_a_number = std::nanf("");
  std::memcpy(&nan[40 + 56 + 8 + 100], &not_a_number, sizeof(not_a_number));  // the first vertex's x
  CHECK_THROWS_WITH(NavMesh::load(write("nan.navmesh", nan)), Contains("tile 0: vertex 0 lies outside"));
}

TEST_CASE("navmesh: a scene with no walkable surface is one error", "[sim][navmesh]") {
  TriangleMesh walls;
  const std::uint32_t m = test::add_material(&walls, "wall", Vec3f(1, 1, 1));
  test::add_quad(&walls, Vec3f(0, 0, 0), Vec3f(0, 0, 4), Vec3f(0, 3, 4), Vec3f(0, 3, 0), m);  // one vertical wall
  CHECK_THROWS_WITH(NavMesh::bake(walls, {}, "walls.glb"), Contains("walls.glb: no navigable floor"));
  CHECK_THROWS_WITH(NavMesh::bake(TriangleMesh{}, {}, "empty.glb"), Contains("empty.glb: navmesh: the scene has no triangles"));
}

}  // namespace
}  // namespace stegnav::sim
