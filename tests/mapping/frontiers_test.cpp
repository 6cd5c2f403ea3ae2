// Frontier extraction on hand-made grids.
#include "stegnav/mapping/frontiers.hpp"

#include <catch2/catch.hpp>

#include <numeric>
#include <nlohmann/json.hpp>

#include "mapping/grid_fixtures.hpp"

namespace stegnav::mapping {
namespace {

int total_cells(const std::vector<Frontier>& frontiers) {
  return std::accumulate(frontiers.begin(), frontiers.end(), 0,
                         [](int sum, const Frontier& f) { return sum + f.size_cells; });
}

// A 2 m free square (cells 10..29) in unexplored space, the agent at its middle.
OccupancyGrid2D free_square() {
  OccupancyGrid2D grid = filled(40, 40, Cell::unexplored);
  set_block(&grid, 10, 29, 10, 29, Cell::free);
  return grid;
}

// A room (rows/cols 5..34 free) walled in (rows/cols 4 and 35), in
// unexplored space.
OccupancyGrid2D walled_room(int cols) {
  OccupancyGrid2D grid = filled(cols, 40, Cell::unexplored);
  set_block(&grid, 4, 35, 4, 35, Cell::occupied);
  set_block(&grid, 5, 34, 5, 34, Cell::free);
  return grid;
}

}  // namespace

TEST_CASE("frontiers: a ring around the agent is cut into sectors of at most 150 degrees", "[mapping]") {
  const GridPlanner planner(free_square(), Vec2f(2.0f, 2.0f));
  // the square's border: 4 x 20 - 4 frontier cells, one 8-connected ring
  const std::vector<std::uint8_t> mask = frontier_cell_mask(planner);
  CHECK(std::count(mask.begin(), mask.end(), 1) == 76);
  FrontierConfig config;
  config.min_cells = 10;
  const std::vector<Frontier> sectors = extract_frontiers(planner, config);
  REQUIRE(sectors.size() == 3);  // 360 degrees -> 3 sectors of 120
  CHECK(total_cells(sectors) == 76);
  for (const Frontier& f : sectors) {
    CHECK(f.span_deg <= 150.0);
    CHECK(f.span_deg >= 90.0);
    CHECK(f.size_cells == static_cast<int>(f.cells.size()));
    CHECK(f.size_cells >= 20);
    CHECK(f.reachable);
  }
  // narrower sectors: ceil(360 / 100) = 4
  config.max_span_deg = 100.0;
  const std::vector<Frontier> quarters = extract_frontiers(planner, config);
  CHECK(quarters.size() == 4);
  CHECK(total_cells(quarters) == 76);
  // a region within the limit stays whole: no split at 360
  config.max_span_deg = 360.0;
  CHECK(extract_frontiers(planner, config).size() == 1);
}

TEST_CASE("frontiers: the minimum size counts the unexplored area an opening leads to", "[mapping]") {
  // the walled room with a 25-cell opening in the top wall onto the unexplored space around it, a 15-cell niche in the
  // right wall closed behind (15 unexplored cells), and one unexplored speck
  // in the room (left unseen between two rays)
  OccupancyGrid2D grid = walled_room(40);
  set_block(&grid, 8, 32, 4, 4, Cell::unexplored);
  set_block(&grid, 35, 35, 10, 24, Cell::unexplored);
  set_block(&grid, 36, 36, 9, 25, Cell::occupied);
  set_block(&grid, 20, 20, 28, 28, Cell::unexplored);
  const GridPlanner planner(grid, center(20, 20));
  FrontierConfig goat;  // min_cells 20
  const std::vector<Frontier> big = extract_frontiers(planner, goat);
  REQUIRE(big.size() == 1);
  CHECK(big[0].size_cells == 25);
  CHECK(big[0].center_cell.row == 5);
  CHECK(big[0].id == FrontierId{0});
  FrontierConfig objectnav;
  objectnav.min_cells = 10;
  const std::vector<Frontier> both = extract_frontiers(planner, objectnav);
  REQUIRE(both.size() == 2);
  // scan order: the top opening's first cell comes first
  CHECK(both[0].size_cells == 25);
  CHECK(both[1].size_cells == 15);
  CHECK(both[1].center_cell.col == 34);
  CHECK(both[0].id == FrontierId{0});
  CHECK(both[1].id == FrontierId{1});
  for (const Frontier& f : both) CHECK(f.reachable);
  // the speck (4 frontier cells round 1 unexplored cell) only at min_cells 1
  FrontierConfig any;
  any.min_cells = 1;
  CHECK(extract_frontiers(planner, any).size() == 3);
}

TEST_CASE("frontiers: a doorway onto an unseen room is kept though its edge is short", "[mapping]") {
  // a walled room with a 0.9 m doorway (9 cells) in its right wall; nothing
  // past it has been seen. Its frontier edge is 9 cells, under min_cells 20,
  // but it opens onto far more than 20 unexplored cells.
  OccupancyGrid2D grid = walled_room(60);
  set_block(&grid, 35, 35, 15, 23, Cell::unexplored);
  const GridPlanner planner(grid, center(20, 20));
  const std::vector<Frontier> frontiers = extract_frontiers(planner, FrontierConfig{});
  REQUIRE(frontiers.size() == 1);
  CHECK(frontiers[0].size_cells == 9);
  CHECK(frontiers[0].center_cell.col == 34);
  CHECK(frontiers[0].center_cell.row == 19);
  CHECK(frontiers[0].reachable);
}

TEST_CASE("frontiers: gain is the unexplored area within the 1 m dilation", "[mapping]") {
  // thick walls left, right and above a free strip; unexplored below row 19
  OccupancyGrid2D grid = filled(50, 50, Cell::unexplored);
  set_block(&grid, 0, 11, 0, 49, Cell::occupied);
  set_block(&grid, 38, 49, 0, 49, Cell::occupied);
  set_block(&grid, 12, 37, 0, 9, Cell::occupied);
  set_block(&grid, 12, 37, 10, 19, Cell::free);
  const GridPlanner planner(grid, center(25, 14));
  const std::vector<Frontier> frontiers = extract_frontiers(planner, FrontierConfig{});
  REQUIRE(frontiers.size() == 1);
  const Frontier& f = frontiers[0];
  CHECK(f.size_cells == 26);  // row 19, columns 12..37, wall-side cells included
  // unexplored within 1 m of row 19: rows 20..29 under it, 26 columns
  CHECK(f.gain_m2 == Approx(10 * 26 * 0.01));
  CHECK(f.center_cell.row == 19);
  CHECK(std::abs(f.center_cell.col - 24.5) <= 0.5);
  REQUIRE(f.reachable);
  CHECK(*f.approach_cell == f.center_cell);  // the centre itself is traversable
  CHECK(f.path_cost_m == Approx((center(f.center_cell.col, 19) - center(25, 14)).norm()).epsilon(1e-5));
  // a narrower dilation counts less: 0.5 m reaches rows 20..24
  FrontierConfig narrow;
  narrow.gain_dilation_m = 0.5;
  CHECK(extract_frontiers(planner, narrow)[0].gain_m2 == Approx(5 * 26 * 0.01));
}

TEST_CASE("frontiers: a frontier behind a gap narrower than the body is found but not reachable", "[mapping]") {
  // a free room and a free pocket joined by a 0.2 m gap; the pocket borders unexplored space
  OccupancyGrid2D grid = filled(60, 40, Cell::unexplored);
  set_block(&grid, 0, 59, 0, 39, Cell::occupied);
  set_block(&grid, 2, 29, 2, 37, Cell::free);    // the room
  set_block(&grid, 31, 45, 2, 37, Cell::free);   // the pocket
  set_block(&grid, 30, 30, 19, 20, Cell::free);  // the gap
  set_block(&grid, 46, 46, 5, 34, Cell::unexplored);
  const GridPlanner planner(grid, center(10, 20));
  FrontierConfig config;
  config.approach_radius_m = 0.5;
  const std::vector<Frontier> frontiers = extract_frontiers(planner, config);
  REQUIRE(frontiers.size() == 1);
  CHECK(frontiers[0].size_cells == 30);
  CHECK_FALSE(frontiers[0].reachable);
  CHECK(std::isinf(frontiers[0].path_cost_m));
}

TEST_CASE("frontiers: ids follow the regions from one call to the next", "[mapping]") {
  OccupancyGrid2D grid = walled_room(40);
  set_block(&grid, 8, 32, 4, 4, Cell::unexplored);
  set_block(&grid, 35, 35, 10, 24, Cell::unexplored);
  FrontierConfig config;
  config.min_cells = 10;
  const std::vector<Frontier> first = extract_frontiers(GridPlanner(grid, center(20, 20)), config);
  REQUIRE(first.size() == 2);
  // the top opening is explored (closed by a wall) and a new one opens on the left
  set_block(&grid, 8, 32, 4, 4, Cell::occupied);
  set_block(&grid, 4, 4, 12, 27, Cell::unexplored);
  const std::vector<Frontier> second = extract_frontiers(GridPlanner(grid, center(20, 20)), config, first);
  REQUIRE(second.size() == 2);
  // the right opening keeps id 1; the left one is new: 2
  for (const Frontier& f : second) {
    if (f.center_cell.col == 34) CHECK(f.id == FrontierId{1});
    if (f.center_cell.col == 5) CHECK(f.id == FrontierId{2});
  }
  CHECK(second[0].id != second[1].id);
}

TEST_CASE("frontier config is read strictly", "[mapping]") {
  const auto parse = [](const char* text) {
    const nlohmann::json json = nlohmann::json::parse(text);
    return read_frontier_config(JsonFields(json, "frontiers.json"));
  };
  CHECK(parse(R"({"min_cells": 10})").min_cells == 10);
  CHECK(parse("{}").max_span_deg == 150.0);
  CHECK_THROWS_WITH(parse(R"({"min_cell": 10})"), "frontiers.json: min_cell: unknown field");
  CHECK_THROWS_WITH(parse(R"({"max_span_deg": 0})"), "frontiers.json: max_span_deg = 0: must be in (0, 360]");
}

}  // namespace stegnav::mapping
