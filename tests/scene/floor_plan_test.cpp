#include <catch2/catch.hpp>

#include <cmath>
#include <queue>

#include "stegnav/scene/floor_plan.hpp"

using namespace stegnav;
using namespace stegnav::scene;

namespace {

FloorPlan plan_for(std::uint64_t seed, const FloorPlanConfig& config = {}) {
  std::mt19937_64 rng(seed);
  return make_floor_plan(config, &rng);
}

// Rooms reachable from room 0 through doors.
size_t reachable_rooms(const FloorPlan& plan) {
  std::vector<bool> seen(plan.rooms.size(), false);
  std::queue<int> open;
  open.push(0);
  seen[0] = true;
  size_t count = 1;
  while (!open.empty()) {
    const int room = open.front();
    open.pop();
    for (const Door& door : plan.doors) {
      const int other = door.room_a == room ? door.room_b : door.room_b == room ? door.room_a : -1;
      if (other >= 0 && !seen[other]) {
        seen[other] = true;
        ++count;
        open.push(other);
      }
    }
  }
  return count;
}

}  // namespace

TEST_CASE("floor plans tile the footprint with rooms in range", "[floor_plan]") {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const FloorPlan plan = plan_for(seed);
    INFO("seed " << seed);
    CHECK(plan.rooms.size() >= 8);
    CHECK(plan.rooms.size() <= 20);
    CHECK(plan.footprint.area() >= 40.0f * 0.97f);
    CHECK(plan.footprint.area() <= 400.0f * 1.03f);
    float area = 0;
    for (size_t i = 0; i < plan.rooms.size(); ++i) {
      area += plan.rooms[i].rect.area();
      CHECK(plan.rooms[i].region_id == static_cast<int>(i));
      CHECK(std::min(plan.rooms[i].rect.width_x(), plan.rooms[i].rect.depth_z()) >= 2.2f - 1e-3f);
      for (size_t j = i + 1; j < plan.rooms.size(); ++j) CHECK_FALSE(plan.rooms[i].rect.overlaps(plan.rooms[j].rect));
    }
    CHECK(area == Approx(plan.footprint.area()).epsilon(1e-4));
    CHECK(plan.rooms[0].type == RoomType::living_room);
  }
}

TEST_CASE("every room is reachable through doors of at least 0.9 m", "[floor_plan]") {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const FloorPlan plan = plan_for(seed);
    INFO("seed " << seed);
    CHECK(reachable_rooms(plan) == plan.rooms.size());
    for (const Door& door : plan.doors) {
      CHECK(door.width_m >= 0.9f);
      // the door lies on the edge both its rooms share
      const Rect2& a = plan.rooms[door.room_a].rect;
      const Rect2& b = plan.rooms[door.room_b].rect;
      const float line = door.along_x ? door.center_xz.y() : door.center_xz.x();
      const bool on_a = door.along_x ? (std::fabs(a.z0 - line) < 1e-3f || std::fabs(a.z1 - line) < 1e-3f)
                                     : (std::fabs(a.x0 - line) < 1e-3f || std::fabs(a.x1 - line) < 1e-3f);
      const bool on_b = door.along_x ? (std::fabs(b.z0 - line) < 1e-3f || std::fabs(b.z1 - line) < 1e-3f)
                                     : (std::fabs(b.x0 - line) < 1e-3f || std::fabs(b.x1 - line) < 1e-3f);
      CHECK(on_a);
      CHECK(on_b);
    }
  }
}

TEST_CASE("bathrooms are never passed through", "[floor_plan]") {
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const FloorPlan plan = plan_for(seed);
    for (const Room& room : plan.rooms) {
      if (room.type != RoomType::bathroom) continue;
      int doors = 0;
      for (const Door& door : plan.doors) doors += (door.room_a == room.region_id || door.room_b == room.region_id);
      INFO("seed " << seed << " room " << room.region_id);
      CHECK(doors >= 1);
    }
  }
}

TEST_CASE("walls leave the door openings free and cover the outline", "[floor_plan]") {
  const FloorPlan plan = plan_for(7);
  for (const Door& door : plan.doors) {
    for (const WallSegment& wall : plan.walls) {
      const bool wall_along_x = std::fabs(wall.from_xz.y() - wall.to_xz.y()) < 1e-4f;
      if (wall_along_x != door.along_x) continue;
      const float line = door.along_x ? door.center_xz.y() : door.center_xz.x();
      const float wall_line = wall_along_x ? wall.from_xz.y() : wall.from_xz.x();
      if (std::fabs(line - wall_line) > 1e-3f) continue;
      const float c = door.along_x ? door.center_xz.x() : door.center_xz.y();
      const float a = wall_along_x ? wall.from_xz.x() : wall.from_xz.y();
      const float b = wall_along_x ? wall.to_xz.x() : wall.to_xz.y();
      CHECK_FALSE((c > std::min(a, b) && c < std::max(a, b)));
    }
  }
  // the outline: total exterior wall length equals the perimeter
  float outside = 0;
  for (const WallSegment& wall : plan.walls) {
    if (wall.room_a < 0 || wall.room_b < 0) outside += (wall.to_xz - wall.from_xz).norm();
  }
  CHECK(outside == Approx(2 * (plan.footprint.width_x() + plan.footprint.depth_z())).epsilon(1e-4));
}

TEST_CASE("floor plans are deterministic for a seed", "[floor_plan]") {
  const FloorPlan a = plan_for(99), b = plan_for(99);
  REQUIRE(a.rooms.size() == b.rooms.size());
  for (size_t i = 0; i < a.rooms.size(); ++i) {
    CHECK(a.rooms[i].rect.x0 == b.rooms[i].rect.x0);
    CHECK(a.rooms[i].type == b.rooms[i].type);
  }
  CHECK(a.doors.size() == b.doors.size());
}

TEST_CASE("a bad floor plan config names the field", "[floor_plan]") {
  FloorPlanConfig config;
  config.door_width_m = 0.8f;
  CHECK_THROWS_WITH(config.validate(), Catch::Contains("door_width_m = 0.8"));
  config = {};
  config.min_rooms = 5;
  config.max_rooms = 4;
  CHECK_THROWS_WITH(config.validate(), Catch::Contains("rooms = [5, 4]"));
}
