// The bird's-eye picture: its size and what is drawn where.
#include "stegnav/mapping/map_picture.hpp"

#include <catch2/catch.hpp>

#include "stegnav/core/image_io.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::mapping {
namespace {

std::array<std::uint8_t, 3> pixel(const RgbImage& image, int x, int y) {
  return {image.at(x, y, 0), image.at(x, y, 1), image.at(x, y, 2)};
}

// The pixel at the centre of a cell, 4 px a cell.
std::array<std::uint8_t, 3> cell_pixel(const RgbImage& image, int col, int row) {
  return pixel(image, col * 4 + 2, row * 4 + 2);
}

}  // namespace

TEST_CASE("map picture: occupancy, frontiers, labels, trajectory and agent are drawn where they are", "[mapping]") {
  // 60 x 40 cells at 0.1 m from (-1, 2): free left half, a wall, unexplored right
  OccupancyGrid2D grid(60, 40, 0.1f, -1.0f, 2.0f);
  for (int row = 0; row < 40; ++row) {
    for (int col = 0; col < 30; ++col) grid.set(CellIndex{col, row}, Cell::free);
    grid.set(CellIndex{30, row}, Cell::occupied);
  }
  MapPictureContent content;
  Frontier frontier;
  frontier.id = FrontierId{3};
  for (int row = 20; row < 40; ++row) frontier.cells.push_back(CellIndex{29, row});
  frontier.center_cell = CellIndex{29, 30};
  frontier.center_xz_m = grid.center_xz(frontier.center_cell);
  content.frontiers.push_back(frontier);
  content.labels.push_back(MapLabel{Vec3f(0.05f, 0.8f, 2.55f), "7 chair"});
  content.trajectory_m = {Vec3f(-0.45f, 0.0f, 5.05f), Vec3f(0.55f, 0.0f, 5.05f)};
  content.agent = BodyPose{Vec3f(0.55f, 0.0f, 5.05f), 180.0};  // looking along +z (down the page)
  content.target_m = Vec3f(4.0f, 0.0f, 3.0f);

  const test::TempDir dir("stegnav-map-picture");
  const std::string path = dir.path("map.png");
  write_map_picture(path, grid, content);
  const RgbImage image = read_rgb_image(path);
  REQUIRE(image.width() == 240);
  REQUIRE(image.height() == 160);
  using Rgb = std::array<std::uint8_t, 3>;
  CHECK(cell_pixel(image, 5, 35) == Rgb{255, 255, 255});  // free
  CHECK(cell_pixel(image, 30, 5) == Rgb{0, 0, 0});        // occupied
  CHECK(cell_pixel(image, 45, 20) == Rgb{160, 160, 160});  // unexplored
  CHECK(cell_pixel(image, 29, 22) == frontier_color(FrontierId{3}));
  // the label's dot at (0.05, 2.55) = cell (10, 5)
  const Rgb dot = cell_pixel(image, 10, 5);
  CHECK(dot != Rgb{255, 255, 255});
  CHECK(dot[2] > dot[1]);  // purple
  // the label's text to the right of its dot is dark on white
  int dark = 0;
  for (int y = 18; y < 30; ++y) {
    for (int x = 48; x < 100; ++x) dark += image.at(x, y, 0) < 100;
  }
  CHECK(dark > 20);
  // the trajectory's middle (0.05, 5.05) = cell (10, 30), the agent at
  // (0.55, 5.05) = cell (15, 30) with its 0.6 m arrow down to pixel y 146,
  // the target's cross at (4, 3) = pixel (200, 40)
  const Rgb path_px = cell_pixel(image, 10, 30);
  CHECK(path_px[2] > 200);
  CHECK(path_px[0] < 100);
  for (const Rgb agent_px : {cell_pixel(image, 15, 30), pixel(image, 62, 140)}) {
    CHECK(agent_px[1] > agent_px[0] + 50);
    CHECK(agent_px[1] > agent_px[2] + 50);
  }
  CHECK(pixel(image, 62, 100) == Rgb{255, 255, 255});  // nothing drawn above the agent
  CHECK(pixel(image, 200, 40)[0] > 200);
  CHECK(pixel(image, 200, 40)[1] < 60);
  CHECK(pixel(image, 204, 44) == Rgb{160, 160, 160});  // beside the cross's arms
  // an empty grid gives one grey cell
  const RgbImage empty = draw_map_picture(OccupancyGrid2D(), MapPictureContent{});
  CHECK(empty.width() == 4);
  CHECK(pixel(empty, 1, 1) == Rgb{160, 160, 160});
  MapPictureConfig bad;
  bad.cell_px = 0;
  CHECK_THROWS_WITH(draw_map_picture(grid, content, bad), "map picture: cell_px = 0: must be in [1, 32]");
}

}  // namespace stegnav::mapping
