// The navigable grid on small scenes written as .glb and loaded back.
#include <catch2/catch.hpp>

#include "nav_test_scenes.hpp"

namespace stegnav::sim {
namespace {

using nav_test::grid_for;
using nav_test::open_room;

using nav_test::at;
using nav_test::room_with_thin_wall;

// A room with a box platform over x in [0, 3] of the given height.
TriangleMesh room_with_platform(float height_m) {
  TriangleMesh mesh = open_room(6.0f, 4.0f);
  test::add_box(&mesh, at(0, 0, -2), at(3, height_m, 2), test::kRoomFloorMaterial);
  return mesh;
}

}  // namespace

TEST_CASE("nav grid: an open room is navigable inside, eroded by the agent radius at the walls", "[sim]") {
  const auto grid = grid_for(open_room(6.0f, 4.0f), "room");  // walls at x = +-3, z = +-2
  CHECK(grid->scene_name() == "room");
  CHECK(grid->island_count() == 1);
  CHECK(grid->is_navigable(at(0, 0, 0)));
  CHECK(grid->is_navigable(at(2.75f, 0, 0)));
  CHECK_FALSE(grid->is_navigable(at(2.85f, 0, 0)));  // 0.15 m from the wall < 0.18 m
  CHECK(grid->is_navigable(at(0, 0, -1.75f)));
  CHECK_FALSE(grid->is_navigable(at(0, 0, -1.85f)));
  CHECK_FALSE(grid->is_navigable(at(3.05f, 0, 0)));  // inside the wall
  CHECK_FALSE(grid->is_navigable(at(0, 2.5f, 0)));   // no floor up there
  CHECK(grid->is_navigable(at(0, 0.3f, 0)));         // feet within the tolerance of the floor
  // free area (6 - 2r) x (4 - 2r) in cells, to a row of cells
  const double expected = (6.0 - 0.36) * (4.0 - 0.36) / (0.05 * 0.05);
  CHECK(static_cast<double>(grid->node_count()) == Approx(expected).epsilon(0.05));

  const NavNodeId node = grid->node_at(at(1.23f, 0.1f, -0.77f));
  REQUIRE(node != kNoNavNode);
  const Vec3f centre = grid->position_of(node);
  CHECK(std::abs(centre.x() - 1.23f) <= 0.025f + 1e-6f);
  CHECK(std::abs(centre.z() + 0.77f) <= 0.025f + 1e-6f);
  CHECK(centre.y() == Approx(0.0f).margin(1e-4));
  CHECK(grid->floor_height_m(node) == Approx(0.0f).margin(1e-4));
  int x = 0, z = 0;
  REQUIRE(grid->column_at(centre, &x, &z));
  CHECK(x == grid->column_x(node));
  CHECK(z == grid->column_z(node));
}

TEST_CASE("nav grid: interior cells are 8-connected, boundary diagonals need both axis links", "[sim]") {
  const auto grid = grid_for(open_room(3.0f, 3.0f), "small_room");
  const NavNodeId middle = grid->node_at(at(0, 0, 0));
  REQUIRE(middle != kNoNavNode);
  int neighbours = 0;
  grid->for_each_neighbor(middle, [&](NavNodeId other, double step_m) {
    ++neighbours;
    const bool diagonal = grid->column_x(other) != grid->column_x(middle) &&
                          grid->column_z(other) != grid->column_z(middle);
    CHECK(step_m == Approx(diagonal ? 0.05 * std::sqrt(2.0) : 0.05).epsilon(1e-4));
  });
  CHECK(neighbours == 8);
  // every diagonal link has both axis links beside it
  for (NavNodeId n = 0; n < static_cast<NavNodeId>(grid->node_count()); ++n) {
    for (int k = 4; k < 8; ++k) {
      if (!grid->linked(n, k)) continue;
      CHECK(grid->linked(n, NavGrid::kNeighborDx[k] > 0 ? 0 : 1));
      CHECK(grid->linked(n, NavGrid::kNeighborDz[k] > 0 ? 2 : 3));
    }
  }
}

TEST_CASE("nav grid: snap finds the nearest navigable cell", "[sim]") {
  const auto grid = grid_for(open_room(6.0f, 4.0f), "room");
  const NavNodeId snapped = grid->snap(at(3.05f, 0, 0.01f));  // inside the wall
  REQUIRE(snapped != kNoNavNode);
  const Vec3f p = grid->position_of(snapped);
  CHECK(p.x() == Approx(2.775f).margin(1e-4));  // the last cell centre 0.18 m or more from the wall
  CHECK(p.z() == Approx(0.025f).margin(1e-4));
  CHECK(grid->snap(at(3.05f, 0, 0), 0.1) == kNoNavNode);  // too far for 0.1 m
  CHECK(grid->snap(at(0, 1.0f, 0)) == kNoNavNode);         // no floor within 0.5 m of y = 1
  CHECK(grid->snap(at(0, 1.0f, 0), 1.0, 1.1) != kNoNavNode);
  const NavNodeId here = grid->node_at(at(0.4f, 0, 0.4f));
  CHECK(grid->snap(at(0.4f, 0, 0.4f)) == here);
}

TEST_CASE("nav grid: islands are connected components, largest first", "[sim]") {
  TriangleMesh mesh = open_room(3.0f, 3.0f, at(6, 0, 0));
  mesh.append(open_room(4.0f, 4.0f));
  const auto grid = grid_for(mesh, "two_rooms");
  REQUIRE(grid->island_count() == 2);
  const NavNodeId big = grid->node_at(at(0, 0, 0)), small = grid->node_at(at(6, 0, 0));
  REQUIRE(big != kNoNavNode);
  REQUIRE(small != kNoNavNode);
  CHECK(grid->island_of(big) == 0);
  CHECK(grid->island_of(small) == 1);
  CHECK(grid->island_size(0) > grid->island_size(1));
  CHECK(grid->island_size(0) + grid->island_size(1) == grid->node_count());
}

TEST_CASE("nav grid: a table blocks the cells under it and within the agent radius", "[sim]") {
  TriangleMesh mesh = open_room(6.0f, 6.0f);
  test::add_box(&mesh, at(-0.5f, 0.72f, -0.4f), at(0.5f, 0.75f, 0.4f), test::kRoomFloorMaterial);
  for (float x : {-0.5f, 0.45f}) {
    for (float z : {-0.4f, 0.35f}) test::add_box(&mesh, at(x, 0, z), at(x + 0.05f, 0.72f, z + 0.05f), 0);
  }
  const auto grid = grid_for(mesh, "table");
  const double floor_tolerance_m = 0.3;
  CHECK_FALSE(grid->is_navigable(at(0, 0, 0), floor_tolerance_m));     // under the top
  CHECK_FALSE(grid->is_navigable(at(0.3f, 0, 0.2f), floor_tolerance_m));
  CHECK_FALSE(grid->is_navigable(at(0.6f, 0, 0), floor_tolerance_m));  // 0.1 m from the edge
  CHECK_FALSE(grid->is_navigable(at(0, 0, -0.5f), floor_tolerance_m));
  CHECK(grid->is_navigable(at(0.75f, 0, 0), floor_tolerance_m));       // 0.25 m from the edge
  CHECK(grid->is_navigable(at(0, 0, 0.65f), floor_tolerance_m));
  // the top is a floor of its own, not linked to the room's
  const NavNodeId top = grid->node_at(at(0, 0.75f, 0), 0.1);
  REQUIRE(top != kNoNavNode);
  CHECK(grid->floor_height_m(top) == Approx(0.75f).margin(1e-3));
  CHECK(grid->island_of(grid->node_at(at(2, 0, 2))) == 0);
  CHECK(grid->island_of(top) != 0);
}

TEST_CASE("nav grid: a zero-thickness wall blocks the agent's radius on both sides", "[sim]") {
  const auto grid = grid_for(room_with_thin_wall(), "thin_wall");
  CHECK_FALSE(grid->is_navigable(at(0.1f, 0, -1)));
  CHECK_FALSE(grid->is_navigable(at(-0.1f, 0, -1)));
  CHECK(grid->is_navigable(at(0.25f, 0, -1)));
  CHECK(grid->is_navigable(at(-0.25f, 0, -1)));
  CHECK(grid->is_navigable(at(0, 0, 1.4f)));  // the doorway
  CHECK(grid->island_count() == 1);
  const Vec3f left = at(-1, 0, 0), right = at(1, 0, 0);
  CHECK_FALSE(grid->segment_walkable(grid->node_at(left), left, right));
  const Vec3f door_left = at(-1, 0, 1.4f), door_right = at(1, 0, 1.4f);
  CHECK(grid->segment_walkable(grid->node_at(door_left), door_left, door_right));
  CHECK(grid->walk_segment(grid->node_at(door_left), door_left, door_right) == grid->node_at(door_right));
}

TEST_CASE("nav grid: steps above the climb are not linked, lower ones are", "[sim]") {
  const auto high = grid_for(room_with_platform(0.2f), "high_step");
  const NavNodeId low_side = high->node_at(at(-1.5f, 0, 0)), high_side = high->node_at(at(1.5f, 0.2f, 0));
  REQUIRE(low_side != kNoNavNode);
  REQUIRE(high_side != kNoNavNode);
  CHECK(high->floor_height_m(high_side) == Approx(0.2f).margin(1e-3));
  CHECK(high->island_of(low_side) != high->island_of(high_side));
  CHECK_FALSE(high->is_navigable(at(-0.1f, 0, 0)));   // the riser is within the radius
  CHECK_FALSE(high->is_navigable(at(0.1f, 0.2f, 0)));  // a drop beyond the climb under the disk

  const auto low = grid_for(room_with_platform(0.05f), "low_step");
  const NavNodeId a = low->node_at(at(-1.5f, 0, 0)), b = low->node_at(at(1.5f, 0.05f, 0));
  REQUIRE(a != kNoNavNode);
  REQUIRE(b != kNoNavNode);
  CHECK(low->island_of(a) == low->island_of(b));
  CHECK(low->island_count() == 1);
  CHECK(low->is_navigable(at(0.02f, 0.05f, 0)));
}

TEST_CASE("nav grid: stairs link only when the riser is within the climb", "[sim]") {
  // three 0.17 m risers, 0.3 m treads, going up along +x from x = 0
  TriangleMesh mesh = open_room(6.0f, 3.0f);
  for (int step = 0; step < 3; ++step) {
    test::add_box(&mesh, at(0.3f * step, 0, -1.5f), at(3, 0.17f * (step + 1), 1.5f), test::kRoomFloorMaterial);
  }
  const Vec3f bottom = at(-1.5f, 0, 0), top = at(2.0f, 0.51f, 0);
  const auto strict = grid_for(mesh, "stairs");  // max_climb_m = 0.10
  REQUIRE(strict->node_at(bottom) != kNoNavNode);
  REQUIRE(strict->node_at(top) != kNoNavNode);
  CHECK(strict->island_of(strict->node_at(bottom)) != strict->island_of(strict->node_at(top)));

  NavGridConfig climber;
  climber.max_climb_m = 0.2;
  const auto relaxed = grid_for(mesh, "stairs", climber);
  REQUIRE(relaxed->node_at(bottom) != kNoNavNode);
  CHECK(relaxed->island_of(relaxed->node_at(bottom)) == relaxed->island_of(relaxed->node_at(top)));
}

TEST_CASE("nav grid: a floor under a ceiling counts, the inside of a wall does not", "[sim]") {
  const auto grid = grid_for(test::make_room(4.0f, 4.0f, 2.5f, 0.2f, test::Ceiling::closed), "closed_room");
  CHECK(grid->is_navigable(at(0, 0, 0)));
  CHECK_FALSE(grid->is_navigable(at(2.1f, 0, 0), 0.1));  // under the wall standing on the slab
  // the roof (top of the ceiling slab, open sky) is an island of its own
  const NavNodeId roof = grid->node_at(at(0, 2.7f, 0), 0.1);
  REQUIRE(roof != kNoNavNode);
  CHECK(grid->island_of(roof) != grid->island_of(grid->node_at(at(0, 0, 0))));
}

TEST_CASE("nav grid: a scene without room for the agent throws naming the scene", "[sim]") {
  TriangleMesh wall;
  test::add_quad(&wall, at(-1, 0, 0), at(1, 0, 0), at(1, 2, 0), at(-1, 2, 0), test::add_material(&wall, "w", Vec3f::Ones()));
  CHECK_THROWS_WITH(grid_for(wall, "wall_only"), Catch::StartsWith("wall_only: no navigable floor"));
  const TriangleMesh tiny = test::make_plane(Vec2f(0, 0), Vec2f(0.3f, 0.3f), 0.0f);
  CHECK_THROWS_WITH(grid_for(tiny, "tiny"), Catch::StartsWith("tiny: no navigable floor"));
}

TEST_CASE("nav grid: config validation names the field and its range", "[sim]") {
  NavGridConfig config;
  config.cell_size_m = 0.0;
  CHECK_THROWS_WITH(config.validate(), "nav.cell_size_m = 0: must be in (0, 1]");
  config = {};
  config.max_climb_m = 1.0;
  CHECK_THROWS_WITH(config.validate(), Catch::StartsWith("nav.max_climb_m = 1: must be in [0, agent_height_m / 2)"));
  config = {};
  config.max_slope_deg = 90.0;
  CHECK_THROWS_WITH(config.validate(), "nav.max_slope_deg = 90: must be in [0, 90)");
  CHECK_NOTHROW(NavGridConfig{}.validate());
}

TEST_CASE("nav grid: building twice gives the same grid", "[sim]") {
  const TriangleMesh mesh = room_with_thin_wall();
  const auto a = grid_for(mesh, "again"), b = grid_for(mesh, "again");
  REQUIRE(a->node_count() == b->node_count());
  REQUIRE(a->island_count() == b->island_count());
  bool same = true;
  for (NavNodeId n = 0; n < static_cast<NavNodeId>(a->node_count()); ++n) {
    same = same && a->floor_height_m(n) == b->floor_height_m(n) && a->column_x(n) == b->column_x(n) &&
           a->column_z(n) == b->column_z(n) && a->island_of(n) == b->island_of(n);
    for (int k = 0; k < 8; ++k) same = same && a->linked(n, k) == b->linked(n, k);
  }
  CHECK(same);
}

}  // namespace stegnav::sim
