// The occupancy map from synthetic depth frames whose geometry is known:
// a floor at y = 0 and one wall plane, ray-traced here pixel by pixel.
#include "stegnav/mapping/occupancy_map.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <optional>

namespace stegnav::mapping {
namespace {

// The wall x = coordinate (axis 0) or z = coordinate (axis 2), from
// bottom_m to top_m above the floor.
struct WallPlane {
  int axis = 2;
  float coordinate_m = -3.05f;
  float bottom_m = 0.0f;
  float top_m = 2.5f;
  bool floor = true;  // the floor y = 0 is there too
};

// z-depth of the first hit of each pixel's ray with the floor (y = 0) or
// the wall; 0 where neither is hit (the sky).
DepthImage render_planes(const Camera& camera, const WallPlane& wall) {
  DepthImage depth(camera.intrinsics.width_px, camera.intrinsics.height_px, 0.0f);
  const Eigen::Matrix3f R = camera.R_world_camera();
  const Vec3f o = camera.pose.position_m;
  for (int y = 0; y < depth.height(); ++y) {
    for (int x = 0; x < depth.width(); ++x) {
      const Vec3f d = R * camera.ray_camera(x, y);  // t along it is the z-depth
      std::optional<float> best;
      if (wall.floor && d.y() < 0.0f) best = -o.y() / d.y();
      const float t_wall = (wall.coordinate_m - o[wall.axis]) / d[wall.axis];
      if (t_wall > 0.0f && (!best || t_wall < *best)) {
        const float y_hit = o.y() + t_wall * d.y();
        if (y_hit >= wall.bottom_m && y_hit <= wall.top_m) best = t_wall;
      }
      if (best) depth.at(x, y) = *best;
    }
  }
  return depth;
}

View view_of(const CameraPose& pose, const WallPlane& wall, int size_px = 256) {
  View view;
  view.camera.intrinsics = CameraIntrinsics{size_px, size_px, 90.0};
  view.camera.pose = pose;
  view.depth = render_planes(view.camera, wall);
  return view;
}

Cell cell_at(const OccupancyGrid2D& grid, float x_m, float z_m) {
  const CellIndex c = grid.cell_of(x_m, z_m);
  return grid.contains(c) ? grid.at(c) : Cell::unexplored;
}

}  // namespace

TEST_CASE("occupancy map: a wall seen at 3.05 m is occupied, the floor before it free, behind it unexplored",
          "[mapping]") {
  OccupancyMap map;
  const View view = view_of(CameraPose{Vec3f(0.0f, 1.5f, 0.0f), 0.0, 0.0}, WallPlane{2, -3.05f});
  const IntegrateStats stats = map.integrate(view, 0.0f);
  // every sampled pixel with a reading (stride 4: pixels 2, 6, ..., 254)
  size_t readings = 0;
  for (int y = 2; y < 256; y += 4) {
    for (int x = 2; x < 256; x += 4) readings += view.depth.at(x, y) > 0.0f;
  }
  CHECK(readings > 64 * 32);  // the lower half and part of the upper half
  CHECK(stats.pixels_used == readings);
  CHECK(stats.occupied_updates > 0);
  const OccupancyGrid2D grid = map.grid(0.0f);
  REQUIRE_FALSE(grid.empty());
  // the wall's row, across the view at that range
  for (float x = -2.5f; x <= 2.5f; x += 0.1f) {
    INFO("x = " << x);
    CHECK(cell_at(grid, x, -3.05f) == Cell::occupied);
  }
  // between the camera and the wall, inside the 90 degree view
  for (float z = -2.85f; z >= -2.85f && z <= -0.45f; z += 0.1f) {
    for (float x = -0.75f * -z; x <= 0.75f * -z; x += 0.1f) {
      INFO("x = " << x << ", z = " << z);
      CHECK(cell_at(grid, x, z) == Cell::free);
    }
  }
  // behind the wall, outside the view, and behind the camera
  CHECK(cell_at(grid, 0.05f, -3.35f) == Cell::unexplored);
  CHECK(cell_at(grid, 1.05f, -4.05f) == Cell::unexplored);
  CHECK(cell_at(grid, 2.55f, -1.05f) == Cell::unexplored);
  CHECK(cell_at(grid, 0.05f, 0.55f) == Cell::unexplored);
  CHECK(grid.count(Cell::occupied) >= 51);
  // the grid spans the known extent plus the margin
  const int margin = OccupancyMapConfig{}.grid_margin_cells;
  for (int row = 0; row < margin; ++row) {
    for (int col = 0; col < grid.cols(); ++col) REQUIRE(grid.at(CellIndex{col, row}) == Cell::unexplored);
  }
}

TEST_CASE("occupancy map: a camera turned and tilted maps the wall in world coordinates", "[mapping]") {
  // yaw 90 looks along -x; tilted down 30 degrees from 1.5 m
  OccupancyMap map;
  const View view = view_of(CameraPose{Vec3f(1.0f, 1.5f, 2.0f), 90.0, -30.0}, WallPlane{0, -1.55f});
  map.integrate(view, 0.0f);
  const OccupancyGrid2D grid = map.grid(0.0f);
  for (float z = 1.45f; z <= 2.55f; z += 0.1f) {
    INFO("z = " << z);
    CHECK(cell_at(grid, -1.55f, z) == Cell::occupied);
    CHECK(cell_at(grid, -0.45f, z) == Cell::free);
    CHECK(cell_at(grid, -1.95f, z) == Cell::unexplored);
  }
  // nothing occupied except the wall's column x in [-1.6, -1.5)
  for (size_t i = 0; i < grid.cells().size(); ++i) {
    if (grid.cells()[i] != Cell::occupied) continue;
    CHECK(grid.center_xz(grid.cell_at(i)).x() == Approx(-1.55f).margin(1e-3));
  }
}

TEST_CASE("occupancy map: missing readings clear nothing, readings beyond range clear up to it", "[mapping]") {
  OccupancyMapConfig config;
  config.max_range_m = 3.0;
  OccupancyMap map(config);
  // a wall 6.05 m away and no floor; then no readings at all
  const View view = view_of(CameraPose{Vec3f(0.0f, 1.5f, 0.0f), 0.0, 0.0}, WallPlane{2, -6.05f, 0.0f, 2.5f, false});
  View blank = view;
  for (int y = 0; y < blank.depth.height(); ++y) {
    for (int x = 0; x < blank.depth.width(); ++x) blank.depth.at(x, y) = 0.0f;
  }
  CHECK(map.integrate(blank, 0.0f).pixels_used == 0);
  CHECK(map.grid(0.0f).empty());
  const IntegrateStats stats = map.integrate(view, 0.0f);
  CHECK(stats.occupied_updates == 0);  // the wall lies beyond the range
  const OccupancyGrid2D grid = map.grid(0.0f);
  CHECK(grid.count(Cell::occupied) == 0);
  CHECK(cell_at(grid, 0.05f, -2.45f) == Cell::free);  // under rays within range
  CHECK(cell_at(grid, 0.05f, -3.55f) == Cell::unexplored);
  CHECK(cell_at(grid, 0.05f, -6.05f) == Cell::unexplored);
}

TEST_CASE("occupancy map: the obstacle band is relative to the floor under the agent", "[mapping]") {
  // a 0.3 m curb at z = -2.05; an overhang from 1.6 m up at z = -1.05
  OccupancyMap map;
  const CameraPose pose{Vec3f(0.0f, 1.5f, 0.0f), 0.0, -20.0};
  View curb = view_of(pose, WallPlane{2, -2.05f, 0.0f, 0.3f});
  map.integrate(curb, 0.0f);
  const OccupancyGrid2D low = map.grid(0.0f);
  CHECK(cell_at(low, 0.05f, -2.05f) == Cell::occupied);  // the curb blocks a body on y = 0
  CHECK(low.count(Cell::occupied) > 20);
  OccupancyMap overhang;
  overhang.integrate(view_of(pose, WallPlane{2, -1.05f, 1.6f, 2.5f}), 0.0f);
  const OccupancyGrid2D under = overhang.grid(0.0f);
  CHECK(cell_at(under, 0.05f, -1.05f) == Cell::free);  // the overhang is above the body
  CHECK(under.count(Cell::occupied) == 0);
  // for a floor at 0.3 m the curb is below the obstacle band
  OccupancyMap raised;
  raised.integrate(curb, 0.3f);
  const OccupancyGrid2D high = raised.grid(0.3f);
  CHECK(cell_at(high, 0.05f, -2.05f) == Cell::free);
  CHECK(high.count(Cell::occupied) == 0);
  // asking the first map for another band recomputes every column; back to
  // the first band gives the first answer
  map.grid(0.3f);
  CHECK(map.grid(0.0f).cells() == low.cells());
}

TEST_CASE("occupancy map: the body's footprint is free, occupied evidence wins", "[mapping]") {
  OccupancyMap map;
  map.mark_footprint(Vec3f(0.0f, 0.0f, 0.0f), 0.18f);
  const OccupancyGrid2D grid = map.grid(0.0f);
  CHECK(cell_at(grid, 0.05f, 0.05f) == Cell::free);
  CHECK(cell_at(grid, -0.05f, -0.05f) == Cell::free);
  CHECK(cell_at(grid, 0.25f, 0.05f) == Cell::unexplored);
  CHECK(grid.count(Cell::free) == 12);  // cell centres within 0.18 m of the origin
}

TEST_CASE("occupancy map: incremental grids equal a grid from scratch", "[mapping]") {
  OccupancyMap incremental, batch;
  std::vector<View> views;
  for (int k = 0; k < 6; ++k) {
    views.push_back(view_of(CameraPose{Vec3f(0.3f * k, 1.5f, 0.0f), 20.0 * k - 50.0, -20.0}, WallPlane{2, -3.05f}, 128));
  }
  for (const View& v : views) {
    incremental.integrate(v, 0.0f);
    incremental.grid(0.0f);  // the cache is refreshed after every frame
  }
  for (const View& v : views) batch.integrate(v, 0.0f);
  const OccupancyGrid2D a = incremental.grid(0.0f), b = batch.grid(0.0f);
  REQUIRE(a.cols() == b.cols());
  REQUIRE(a.rows() == b.rows());
  CHECK(a.origin_x_m() == b.origin_x_m());
  CHECK(a.cells() == b.cells());
}

TEST_CASE("occupancy map config is read strictly", "[mapping]") {
  const auto parse = [](const char* text) {
    const nlohmann::json json = nlohmann::json::parse(text);
    return read_occupancy_map_config(JsonFields(json, "map.json"));
  };
  const OccupancyMapConfig c = parse(R"({"pixel_stride": 2, "max_range_m": 4.5})");
  CHECK(c.pixel_stride == 2);
  CHECK(c.max_range_m == 4.5);
  CHECK(c.resolution_m == OccupancyMapConfig{}.resolution_m);
  CHECK_THROWS_WITH(parse(R"({"pixel_strid": 2})"), "map.json: pixel_strid: unknown field");
  CHECK_THROWS_WITH(parse(R"({"pixel_stride": 0})"), "map.json: pixel_stride = 0: must be in [1, 64]");
  CHECK_THROWS_WITH(parse(R"({"agent_height_m": 0.1})"),
                    "map.json: agent_height_m = 0.1: must be in (min_obstacle_height_m, 5]");
  OccupancyMapConfig bad;
  bad.resolution_m = 0.0;
  CHECK_THROWS_WITH(OccupancyMap(bad), "occupancy map: resolution_m = 0: must be in [0.02, 1]");
}

}  // namespace stegnav::mapping
