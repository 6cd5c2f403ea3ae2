// The world model's bump memory: a collision marks the cell beyond where the
// body stopped, and a walled-in body can forget the bumps around it.
#include <catch2/catch.hpp>

#include "stegnav/agent/world_model.hpp"

namespace stegnav::agent {

TEST_CASE("world model: a bump blocks the cell ahead until it is forgotten", "[agent]") {
  const StegnavConfig config;
  WorldModel world(config, RoomPriors{});
  BodyPose pose;  // at the origin, facing -z
  world.refresh(pose);
  const mapping::OccupancyGrid2D& before = world.grid();
  const mapping::CellIndex ahead = before.cell_of(0.0f, -0.3f);
  REQUIRE(before.contains(ahead));
  CHECK(before.at(ahead) != mapping::Cell::occupied);

  world.mark_blocked_ahead(pose, 0.3);
  world.refresh(pose);
  CHECK(world.grid().at(world.grid().cell_of(0.0f, -0.3f)) == mapping::Cell::occupied);

  // bumps farther than the radius stay; the near one goes
  BodyPose far = pose;
  far.position_m = Vec3f(0.0f, 0.0f, 0.7f);
  far.yaw_deg = 180.0;  // facing +z: the bump at z = 1.0
  world.mark_blocked_ahead(far, 0.3);
  CHECK(world.forget_blocked_near(Vec3f::Zero(), 0.5) == 1);
  world.refresh(pose);
  CHECK(world.grid().at(world.grid().cell_of(0.0f, -0.3f)) != mapping::Cell::occupied);
  CHECK(world.grid().at(world.grid().cell_of(0.0f, 1.0f)) == mapping::Cell::occupied);
  CHECK(world.forget_blocked_near(Vec3f::Zero(), 0.5) == 0);
}

}  // namespace stegnav::agent
