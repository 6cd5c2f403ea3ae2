// Geodesic distances and paths against analytic shortest paths.
#include <catch2/catch.hpp>

#include <cmath>

#include "nav_test_scenes.hpp"
#include "stegnav/sim/geodesic.hpp"

namespace stegnav::sim {
namespace {

using nav_test::grid_for;
using nav_test::open_room;

using nav_test::at;
using nav_test::room_with_thin_wall;

// Shortest path of a disc of radius r from s to g around the point c (both
// on the same side of a wall ending at c): tangent, arc, tangent.
double around_point_m(const Vec2f& s, const Vec2f& g, const Vec2f& c, double r) {
  const double d1 = (s - c).norm(), d2 = (g - c).norm();
  const double inner = std::acos((s - c).dot(g - c) / (d1 * d2));  // angle on the wall's side
  const double theta = 2.0 * kPi - inner - std::acos(r / d1) - std::acos(r / d2);
  return std::sqrt(d1 * d1 - r * r) + std::sqrt(d2 * d2 - r * r) + r * theta;
}

// Every consecutive pair of waypoints is walkable on the grid.
bool path_walkable(const NavGrid& grid, const std::vector<Vec3f>& path) {
  for (size_t i = 1; i < path.size(); ++i) {
    const NavNodeId from = grid.node_at(path[i - 1]);
    if (from == kNoNavNode || !grid.segment_walkable(from, path[i - 1], path[i])) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("geodesic: L-shaped corridors match the analytic shortest path within 2%", "[sim]") {
  const double radius_m = NavGridConfig{}.agent_radius_m;
  for (const test::LCorridorSpec& spec : {test::LCorridorSpec{}, test::LCorridorSpec{1.6f, 8.0f, 6.0f, 2.5f, 0.1f}}) {
    const auto grid = grid_for(test::make_l_corridor(spec), "corridor");
    GeodesicPlanner planner(*grid);
    const Vec3f start = test::l_corridor_start_m(spec, 0.5f), goal = test::l_corridor_goal_m(spec, 0.5f);
    const double expected = test::l_corridor_geodesic_m(spec, start, goal, radius_m);
    const std::optional<double> measured = planner.distance(start, goal);
    REQUIRE(measured);
    INFO("L corridor " << spec.width_m << " x " << spec.arm_x_m << " x " << spec.arm_z_m << ": expected "
                       << expected << " m, measured " << *measured << " m");
    CHECK(*measured == Approx(expected).epsilon(0.02));
    CHECK(*measured >= expected - 0.05);  // never much shorter than the true path
    // the reverse direction agrees
    CHECK(*planner.distance(goal, start) == Approx(*measured).epsilon(0.01));
  }
}

TEST_CASE("geodesic: straight, diagonal and oblique lines in an open room", "[sim]") {
  const auto grid = grid_for(open_room(10.0f, 10.0f), "open_room");
  GeodesicPlanner planner(*grid);
  const std::pair<Vec3f, Vec3f> lines[] = {
      {at(-4, 0, 0), at(4, 0, 0)},            // along x
      {at(0.3f, 0, 4), at(0.3f, 0, -4)},      // along z
      {at(-4, 0, -4), at(4, 0, 4)},           // diagonal
      {at(-4, 0, -1.657f), at(4, 0, 1.657f)}, // 22.5 degrees: the octile grid's worst case
      {at(-3.1f, 0, 2.2f), at(3.7f, 0, -0.9f)},
  };
  for (const auto& [from, to] : lines) {
    const double straight = (to - from).norm();
    const std::optional<double> measured = planner.distance(from, to);
    REQUIRE(measured);
    INFO("straight " << straight << " m, measured " << *measured << " m");
    CHECK(*measured == Approx(straight).epsilon(0.005));
    const std::vector<Vec3f> path = planner.shortest_path(from, to);
    CHECK(path.size() == 2);  // no corner in an empty room
  }
}

TEST_CASE("geodesic: a doorway in a thin wall is the only way through", "[sim]") {
  const auto grid = grid_for(room_with_thin_wall(), "thin_wall");
  GeodesicPlanner planner(*grid);
  const Vec3f from = at(-1, 0, 0), to = at(1, 0, 0);
  const double expected = around_point_m(Vec2f(-1, 0), Vec2f(1, 0), Vec2f(0, 0.8f), 0.18);
  const std::optional<double> measured = planner.distance(from, to);
  REQUIRE(measured);
  INFO("expected " << expected << " m, measured " << *measured << " m");
  CHECK(*measured == Approx(expected).epsilon(0.02));

  const std::vector<Vec3f> path = planner.shortest_path(from, to);
  REQUIRE(path.size() >= 3);
  CHECK(path.front().isApprox(from, 1e-5f));
  CHECK(path.back().isApprox(to, 1e-5f));
  CHECK(path_walkable(*grid, path));
  CHECK(polyline_length_m(path) == Approx(*measured).epsilon(1e-9));
  bool through_door = false;
  for (const Vec3f& p : path) through_door = through_door || p.z() > 0.8f;
  CHECK(through_door);
}

TEST_CASE("geodesic: unreachable and non-navigable ends give nullopt", "[sim]") {
  TriangleMesh mesh = open_room(3.0f, 3.0f, at(6, 0, 0));
  mesh.append(open_room(4.0f, 4.0f));
  const auto grid = grid_for(mesh, "two_rooms");
  GeodesicPlanner planner(*grid);
  CHECK_FALSE(planner.distance(at(0, 0, 0), at(6, 0, 0)));
  CHECK(planner.shortest_path(at(0, 0, 0), at(6, 0, 0)).empty());
  CHECK_FALSE(planner.distance(at(0, 0, 0), at(2.05f, 0, 0)));  // inside the wall
  CHECK_FALSE(planner.distance(at(0, 0, 0), at(1, 1.5f, 0)));   // in the air
  CHECK_FALSE(planner.distance_to_nearest(at(0, 0, 0), {at(6, 0, 0), at(5.5f, 0, 0.5f)}));
  CHECK_FALSE(planner.distance_to_nearest(at(0, 0, 0), {}));
  // within the snap tolerance of the navigable edge (x = 1.8 - 0.025) counts
  CHECK(planner.snap(at(1.85f, 0, 0)) != kNoNavNode);
  CHECK(planner.distance(at(0, 0, 0), at(1.85f, 0, 0)).value_or(0.0) == Approx(1.85).margin(0.03));
  CHECK(planner.distance(at(0.5f, 0, 0.5f), at(0.5f, 0, 0.5f)).value_or(-1.0) == Approx(0.0).margin(1e-9));
}

TEST_CASE("geodesic: distance_to_nearest picks the geodesically nearest target", "[sim]") {
  const auto grid = grid_for(room_with_thin_wall(), "thin_wall");
  GeodesicPlanner planner(*grid);
  const Vec3f from = at(-1, 0, -1);
  // behind the wall (Euclidean 2 m, walkable ~4.6 m), on the same side (2.9 m), inside nothing
  const std::vector<Vec3f> targets = {at(1, 0, -1), at(-2.5f, 0, 1.5f), at(0, 0, -1), at(-2.5f, 5, 1.5f)};
  size_t nearest = 99;
  const std::optional<double> d = planner.distance_to_nearest(from, targets, &nearest);
  REQUIRE(d);
  CHECK(nearest == 1);
  CHECK(*d == Approx(*planner.distance(from, targets[1])).epsilon(0.005));
  // only the far one left
  const std::optional<double> far = planner.distance_to_nearest(from, {targets[0]}, &nearest);
  REQUIRE(far);
  CHECK(nearest == 0);
  CHECK(*far == Approx(*planner.distance(from, targets[0])).epsilon(0.005));
  CHECK(*far > 4.0);
}

TEST_CASE("geodesic: the distance field bounds the smoothed distance", "[sim]") {
  TriangleMesh mesh = room_with_thin_wall();
  mesh.append(open_room(3.0f, 3.0f, at(8, 0, 0)));
  const auto grid = grid_for(mesh, "field");
  GeodesicPlanner planner(*grid);
  const Vec3f from = at(-1, 0, 0);
  const std::vector<float> field = planner.distance_field(from);
  REQUIRE(field.size() == grid->node_count());
  CHECK(field[grid->node_at(from)] == 0.0f);
  CHECK(std::isinf(field[grid->node_at(at(8, 0, 0))]));
  for (const Vec3f& to : {at(1, 0, 0), at(2.5f, 0, -1.5f), at(-2.5f, 0, 1.5f)}) {
    const double smoothed = *planner.distance(from, to);
    const double grid_m = field[grid->node_at(to)];
    CHECK(grid_m >= smoothed - 0.05);
    CHECK(grid_m <= 1.0825 * smoothed + 0.1);
  }
  CHECK(grid_distance_field(*grid, kNoNavNode).size() == grid->node_count());
}

}  // namespace stegnav::sim
