#include "stegnav/mapping/rooms.hpp"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "mapping/synthetic_views.hpp"

namespace stegnav::mapping {
namespace {

// Two 4 m x 4 m rooms side by side along x (0.1 m cells), split by a wall
// one cell thick at column 40 with an opening of door_cells cells, the
// whole ringed by walls.
OccupancyGrid2D two_rooms(int door_cells) {
  OccupancyGrid2D grid(83, 42, 0.1f, -4.15f, -2.1f);
  for (int r = 0; r < grid.rows(); ++r) {
    for (int c = 0; c < grid.cols(); ++c) {
      const bool ring = r == 0 || c == 0 || r == grid.rows() - 1 || c == grid.cols() - 1;
      const bool divider = c == 41 && !(r >= 21 - door_cells / 2 && r < 21 - door_cells / 2 + door_cells);
      grid.set({c, r}, ring || divider ? Cell::occupied : Cell::free);
    }
  }
  return grid;
}

ObjectNode node_at(std::uint32_t id, const std::string& category, float x_m, float z_m) {
  ObjectNode node;
  node.id = ObjectId{id};
  node.category = category;
  node.box.extend(Vec3f(x_m - 0.2f, 0.0f, z_m - 0.2f));
  node.box.extend(Vec3f(x_m + 0.2f, 0.6f, z_m + 0.2f));
  return node;
}

const std::string kPriors = std::string(STEGNAV_SOURCE_DIR) + "/configs/priors/room_categories.json";

}  // namespace

TEST_CASE("a hand-made two-room grid with a door segments into two rooms", "[mapping]") {
  const OccupancyGrid2D grid = two_rooms(9);  // a 0.9 m door
  const RoomMap rooms = segment_rooms(grid);
  REQUIRE(rooms.rooms().size() == 2);
  const std::optional<RoomId> west = rooms.room_at(grid.cell_of(-2.0f, 0.0f));
  const std::optional<RoomId> east = rooms.room_at(grid.cell_of(2.0f, 0.0f));
  REQUIRE(west.has_value());
  REQUIRE(east.has_value());
  CHECK(*west != *east);
  // every free cell belongs to a room; the split runs through the door
  size_t assigned = 0;
  for (const Room& room : rooms.rooms()) {
    assigned += room.cells.size();
    CHECK(room.area_m2 == Approx(room.cells.size() * 0.01f));
    CHECK(room.area_m2 > 14.0f);
    CHECK(room.area_m2 < 18.0f);
    CHECK(room.label == cat("room ", to_int(room.id)));
  }
  CHECK(assigned == grid.count(Cell::free));
  CHECK(rooms.room(*west).center_xz_m.x() == Approx(-2.1f).margin(0.15));
  CHECK(rooms.room(*east).center_xz_m.x() == Approx(2.1f).margin(0.15));
  // occupied cells are in no room; room_near finds the nearest room cell
  CHECK_FALSE(rooms.room_at(grid.cell_of(0.0f, -1.0f)).has_value());
  CHECK(rooms.room_near(Vec3f(-4.12f, 0.0f, 0.0f), 0.5f) == west);
  CHECK_FALSE(rooms.room_near(Vec3f(-9.0f, 0.0f, 0.0f), 0.5f).has_value());
}

TEST_CASE("an opening wider than the door clearance joins two areas into one room", "[mapping]") {
  const RoomMap rooms = segment_rooms(two_rooms(30));  // 3 m: a wide arch
  CHECK(rooms.rooms().size() == 1);
  // a closed divider: two rooms, each reached by no door
  CHECK(segment_rooms(two_rooms(0)).rooms().size() == 2);
  // an empty map has no rooms
  CHECK(segment_rooms(OccupancyGrid2D(10, 10, 0.1f, 0.0f, 0.0f)).rooms().empty());
}

TEST_CASE("room types come from the objects inside each room", "[mapping]") {
  const OccupancyGrid2D grid = two_rooms(9);
  RoomMap rooms = segment_rooms(grid);
  REQUIRE(rooms.rooms().size() == 2);
  const RoomPriors priors = read_room_priors_file(kPriors);
  // a bed against the west room's wall (on occupied cells), a nightstand beside it
  const std::vector<ObjectNode> nodes = {node_at(1, "bed", -4.1f, 0.0f), node_at(2, "nightstand", -3.0f, 1.0f),
                                         node_at(3, "plant", 2.0f, 1.0f)};
  label_rooms(nodes, priors, &rooms);
  const RoomId west = *rooms.room_at(grid.cell_of(-2.0f, 0.0f));
  const RoomId east = *rooms.room_at(grid.cell_of(2.0f, 0.0f));
  CHECK(rooms.room(west).type == "bedroom");
  CHECK(rooms.room(west).label == "bedroom");
  CHECK(rooms.room(east).type.empty());  // a plant says too little
  CHECK(rooms.room(east).label == cat("room ", to_int(east)));

  // the scene graph's nodes take the label of the room they stand in
  SceneGraph graph;
  graph.integrate(test::patch_view(Vec3f(-2.0f, 0.5f, 1.5f), 0.0, 1.5f, "bed"), 0);
  graph.integrate(test::patch_view(Vec3f(2.0f, 0.5f, 1.5f), 0.0, 1.5f, "plant", {20, 200, 20}), 0);
  REQUIRE(graph.nodes().size() == 2);
  graph.assign_rooms(rooms);
  CHECK(graph.nodes()[0].room == "bedroom");
  CHECK(graph.nodes()[1].room == cat("room ", to_int(east)));
}

TEST_CASE("rooms of one inferred type get numbered labels", "[mapping]") {
  const OccupancyGrid2D grid = two_rooms(9);
  RoomMap rooms = segment_rooms(grid);
  label_rooms({node_at(1, "toilet", -2.0f, 0.0f), node_at(2, "toilet", 2.0f, 0.0f)}, read_room_priors_file(kPriors),
              &rooms);
  for (const Room& room : rooms.rooms()) CHECK(room.label == cat("bathroom ", to_int(room.id)));
  RoomSegmentationConfig bad;
  bad.door_clearance_m = 0.0f;
  CHECK_THROWS_WITH(segment_rooms(grid, bad), Catch::Contains("door_clearance_m = 0: must be > 0"));
}

}  // namespace stegnav::mapping
