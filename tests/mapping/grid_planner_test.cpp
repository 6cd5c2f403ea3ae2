// Planning on hand-made grids with known shortest paths.
#include "stegnav/mapping/grid_planner.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include <nlohmann/json.hpp>

#include "sim/nav_test_scenes.hpp"
#include "stegnav/mapping/occupancy_map.hpp"
#include "stegnav/sim/navmesh_raster.hpp"
#include "stegnav/sim/renderer.hpp"

#include "mapping/grid_fixtures.hpp"

namespace stegnav::mapping {
namespace {

double polyline_m(const std::vector<Vec2f>& path) {
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

}  // namespace

TEST_CASE("grid planner: on an empty grid the field is octile and the path straight", "[mapping]") {
  const GridPlanner planner(filled(50, 50), center(5, 5));
  REQUIRE(planner.start_cell() == CellIndex{5, 5});
  const CellIndex goal{45, 25};  // 40 columns and 20 rows away
  CHECK(planner.field_cost_m(goal) == Approx(20 * std::sqrt(2.0) * 0.1 + 20 * 0.1).epsilon(1e-5));
  CHECK(planner.field_cost_m(CellIndex{5, 45}) == Approx(4.0).epsilon(1e-5));
  const std::vector<Vec2f> path = planner.path_to(goal);
  REQUIRE(path.size() == 2);
  CHECK((path.front() - center(5, 5)).norm() < 1e-5);
  CHECK((path.back() - center(45, 25)).norm() < 1e-5);
  CHECK(*planner.path_cost_m(goal) == Approx(std::hypot(4.0, 2.0)).epsilon(1e-5));
  // the agent's own position starts the path when its cell is the start
  const GridPlanner off_centre(filled(50, 50), Vec2f(0.52f, 0.58f));
  CHECK((off_centre.path_to(goal).front() - Vec2f(0.52f, 0.58f)).norm() < 1e-6);
  CHECK_FALSE(planner.reachable(CellIndex{50, 0}));
  CHECK(std::isinf(planner.field_cost_m(CellIndex{-1, 3})));
}

TEST_CASE("grid planner: a wall forces a detour around its end", "[mapping]") {
  // a wall along x = 2.5 from z = 0 to 4 (rows 0..39) in a 5 m square
  OccupancyGrid2D grid = filled(50, 50);
  set_block(&grid, 25, 25, 0, 39, Cell::occupied);
  const GridPlanner planner(grid, center(10, 10));
  const CellIndex goal{40, 10};
  REQUIRE(planner.reachable(goal));
  // the body's centre passes the wall end (2.5 .. 2.6, 4.0) at least the
  // radius away: two straight legs to (2.55, 4.18) bound the length below.
  // Line of sight over whole cells keeps up to one more cell of clearance
  // round the corner: measured 7.31 m, 5.3% over the bound; allow 6%
  const double lower = 2.0 * std::hypot(1.5, 4.18 - 1.05), upper = 1.06 * lower;
  const double cost = *planner.path_cost_m(goal);
  INFO("detour " << cost << " m, bounds [" << lower << ", " << upper << "]");
  CHECK(cost >= lower - 1e-6);
  CHECK(cost <= upper);
  CHECK(planner.field_cost_m(goal) >= cost);  // the octile field is never shorter
  // every leg of the path is in sight over traversable cells
  const std::vector<Vec2f> path = planner.path_to(goal);
  REQUIRE(path.size() >= 3);
  for (size_t i = 1; i < path.size(); ++i) CHECK(planner.line_of_sight(path[i - 1], path[i]));
  CHECK(polyline_m(path) == Approx(cost));
  CHECK_FALSE(planner.line_of_sight(center(10, 10), center(40, 10)));
}

TEST_CASE("grid planner: inflation closes a gap narrower than the body", "[mapping]") {
  // a wall across the grid at column 25 with a gap of `gap` cells
  const auto planner_with_gap = [](int gap, double radius_m) {
    OccupancyGrid2D grid = filled(50, 50);
    set_block(&grid, 25, 25, 0, 49, Cell::occupied);
    set_block(&grid, 25, 25, 20, 20 + gap - 1, Cell::free);
    GridPlannerConfig config;
    config.agent_radius_m = radius_m;
    return GridPlanner(grid, center(10, 20), config);
  };
  const CellIndex goal{40, 20};
  CHECK_FALSE(planner_with_gap(3, 0.18).reachable(goal));  // 0.3 m < 2 x 0.18 m
  CHECK(planner_with_gap(6, 0.18).reachable(goal));        // 0.6 m
  CHECK(planner_with_gap(3, 0.10).reachable(goal));        // 0.3 m > 2 x 0.10 m
  // cells closer than the radius to the wall are not traversable
  const GridPlanner planner = planner_with_gap(6, 0.18);
  CHECK_FALSE(planner.traversable(CellIndex{24, 5}));  // 0.05 m from the wall's face
  CHECK_FALSE(planner.traversable(CellIndex{23, 5}));  // 0.15 m
  CHECK(planner.traversable(CellIndex{22, 5}));        // 0.25 m
}

TEST_CASE("grid planner: goal points project onto the agent's island", "[mapping]") {
  // a 0.5 m table (occupied) in the open, and a closed pocket in a corner
  OccupancyGrid2D grid = filled(50, 50);
  set_block(&grid, 30, 34, 30, 34, Cell::occupied);
  set_block(&grid, 0, 10, 40, 40, Cell::occupied);
  set_block(&grid, 10, 10, 40, 49, Cell::occupied);
  const GridPlanner planner(grid, center(10, 10));
  const Vec2f table(3.25f, 3.25f);
  const std::optional<CellIndex> near_table = planner.nearest_reachable_cell(table);
  REQUIRE(near_table);
  CHECK(planner.reachable(*near_table));
  // the table's half side plus the radius, on the cell lattice
  const double d = (grid.center_xz(*near_table) - table).norm();
  CHECK(d >= 0.25 + 0.18);
  CHECK(d <= 0.25 + 0.18 + 0.1);
  // a point inside the pocket projects outside it, onto the island
  const Vec2f pocket(0.45f, 4.55f);
  const std::optional<CellIndex> near_pocket = planner.nearest_reachable_cell(pocket);
  REQUIRE(near_pocket);
  CHECK(near_pocket->row < 40);
  CHECK_FALSE(planner.reachable(grid.cell_of(pocket.x(), pocket.y())));
  CHECK_FALSE(planner.nearest_reachable_cell(pocket, 0.2));  // none within 0.2 m
  // the island mask holds exactly the reachable cells
  const std::vector<std::uint8_t> island = planner.island_mask();
  for (size_t i = 0; i < island.size(); ++i) REQUIRE((island[i] != 0) == planner.reachable(grid.cell_at(i)));
  CHECK(island[grid.index(grid.cell_of(pocket.x(), pocket.y()))] == 0);
}

TEST_CASE("grid planner: an agent touching a wall starts from the nearest traversable cell", "[mapping]") {
  OccupancyGrid2D grid = filled(30, 30);
  set_block(&grid, 15, 15, 0, 29, Cell::occupied);
  const Vec2f agent = center(14, 10);  // right against the wall
  const GridPlanner planner(grid, agent);
  REQUIRE(planner.start_cell());
  CHECK(*planner.start_cell() == CellIndex{12, 10});
  CHECK(planner.reachable(CellIndex{2, 2}));
  GridPlannerConfig tight;
  tight.start_search_radius_m = 0.1;
  CHECK_FALSE(GridPlanner(grid, agent, tight).start_cell());
  CHECK_FALSE(GridPlanner(grid, agent, tight).reachable(CellIndex{2, 2}));
}

TEST_CASE("grid planner: unexplored cells are traversable only when asked, at a higher cost", "[mapping]") {
  // two free rooms joined by an unexplored strip
  OccupancyGrid2D grid = filled(40, 10);
  set_block(&grid, 15, 24, 0, 9, Cell::unexplored);
  const CellIndex goal{35, 5};
  CHECK_FALSE(GridPlanner(grid, center(5, 5)).reachable(goal));
  GridPlannerConfig optimistic;
  optimistic.unexplored_traversable = true;
  optimistic.unexplored_cost_factor = 3.0;
  const GridPlanner planner(grid, center(5, 5), optimistic);
  REQUIRE(planner.reachable(goal));
  // 10 free steps, 10 unexplored steps at 3x, 10 free steps
  CHECK(planner.field_cost_m(goal) == Approx(1.0 + 3.0 + 1.0).epsilon(1e-5));
  CHECK(*planner.path_cost_m(goal) == Approx(1.0 + 3.0 + 1.0).epsilon(1e-5));
}

TEST_CASE("grid planner config is read strictly", "[mapping]") {
  const auto parse = [](const char* text) {
    const nlohmann::json json = nlohmann::json::parse(text);
    return read_grid_planner_config(JsonFields(json, "plan.json"));
  };
  const GridPlannerConfig c = parse(R"({"agent_radius_m": 0.2, "unexplored_traversable": true})");
  CHECK(c.agent_radius_m == 0.2);
  CHECK(c.unexplored_traversable);
  CHECK_THROWS_WITH(parse(R"({"radius": 0.2})"), "plan.json: radius: unknown field");
  CHECK_THROWS_WITH(parse(R"({"unexplored_cost_factor": 0.5})"),
                    "plan.json: unexplored_cost_factor = 0.5: must be in [1, 100]");
  CHECK_THROWS_WITH(parse(R"({"unexplored_traversable": 1})"),
                    "plan.json: unexplored_traversable: expected a boolean, got 1");
}

}  // namespace stegnav::mapping

// ---------------------------------------------------------------------------
// Against the simulator: the agent's own map of an L corridor, explored by
// rendering depth from poses all along it, planned on, and compared with the
// simulator's geodesic (tests may use the simulator; the mapping stage never does).

namespace stegnav::mapping {

TEST_CASE("grid planner: path costs on a fully explored L corridor match the simulator's geodesic", "[mapping]") {
  const test::LCorridorSpec spec{1.6f, 8.0f, 6.0f, 2.5f, 0.1f};
  const sim::RayCasterPtr caster = sim::nav_test::load_via_glb(test::make_l_corridor(spec), "l_corridor");
  // the simulator's navmesh for GOAT-Bench's body (radius 0.17 m: Recast erodes 4 whole 5 cm cells)
  const auto navmesh = sim::nav_test::navmesh_of(*caster, sim::goat_navmesh_settings());
  sim::RenderConfig render;
  render.threads = 1;
  const auto renderer = sim::make_renderer(sim::RendererKind::embree, caster, render);

  // views every 0.5 m along both arms' centre lines, 12 headings, level and tilted down
  std::vector<Vec3f> poses;
  const float w = spec.width_m;
  for (float x = 0.4f; x <= spec.arm_x_m - 0.4f; x += 0.5f) poses.emplace_back(x, 0.0f, 0.5f * w);
  for (float z = w + 0.2f; z <= spec.arm_z_m - 0.4f; z += 0.5f) poses.emplace_back(spec.arm_x_m - 0.5f * w, 0.0f, z);
  OccupancyMap map;
  sim::Frame frame;
  View view;
  view.camera.intrinsics = CameraIntrinsics{256, 256, 90.0};
  for (const Vec3f& p : poses) {
    for (int k = 0; k < 12; ++k) {
      for (const double pitch_deg : {0.0, -30.0}) {
        view.camera.pose = CameraPose{p + Vec3f(0.0f, 1.5f, 0.0f), 30.0 * k, pitch_deg};
        renderer->render(view.camera, &frame);
        view.depth = frame.depth;
        map.integrate(view, 0.0f);
      }
    }
    map.mark_footprint(p, 0.18f);
  }
  const OccupancyGrid2D grid = map.grid(0.0f);

  // fully explored: the map's island covers the simulator's navigable cells
  const Vec3f start = test::l_corridor_start_m(spec, 0.5f);
  const GridPlanner from_start(grid, Vec2f(start.x(), start.z()));
  size_t samples = 0, on_island = 0;
  const sim::NavMeshRaster raster(*navmesh, sim::NavLattice::covering(navmesh->bounds_m(), 0.05));
  raster.for_each([&](int i, int j, const sim::NavSample& sample) {
    ++samples;
    on_island += from_start.reachable(grid.cell_of(raster.position_m(i, j, sample)));
  });
  const double coverage = static_cast<double>(on_island) / samples;
  INFO("share of the simulator's navigable cells on the map's island: " << coverage);
  CHECK(coverage > 0.85);  // measured 0.929: the coarser inflation gives up the points nearest the walls
  CHECK(grid.count(Cell::occupied) > 100);

  // path costs between pairs, against the simulator's geodesic
  sim::NavMeshQuery geodesic(navmesh);
  const Vec3f goal = test::l_corridor_goal_m(spec, 0.5f);
  const Vec3f corner(spec.arm_x_m - 0.5f * w, 0.0f, 0.5f * w), middle(3.0f, 0.0f, 0.5f * w);
  const std::pair<Vec3f, Vec3f> pairs[] = {{start, goal}, {middle, goal}, {start, corner}, {goal, middle},
                                           {Vec3f(1.0f, 0.0f, 1.2f), Vec3f(7.5f, 0.0f, 4.0f)}};
  double worst = 0.0;
  for (const auto& [from, to] : pairs) {
    const std::optional<double> truth = geodesic.distance(from, to);
    REQUIRE(truth);
    const GridPlanner planner(grid, Vec2f(from.x(), from.z()));
    const std::optional<double> cost = planner.path_cost_m(grid.cell_of(to));
    REQUIRE(cost);
    CHECK(*cost >= 0.995 * *truth);  // the map's paths keep at least the body's clearance
    const double error = std::abs(*cost - *truth) / *truth;
    worst = std::max(worst, error);
    UNSCOPED_INFO("(" << from.x() << ", " << from.z() << ") -> (" << to.x() << ", " << to.z() << "): map "
                      << *cost << " m, simulator " << *truth << " m, error " << 100.0 * error << "%");
  }
  // measured: 0.7% to 2.8% longer (whole-cell clearance at 0.1 m), never shorter than 0.5%
  INFO("worst relative error " << 100.0 * worst << "%");
  CHECK(worst < 0.05);
}

}  // namespace stegnav::mapping
