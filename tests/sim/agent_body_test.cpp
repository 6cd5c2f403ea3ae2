// The agent body on the navmesh: discrete actions, collisions with and
// without sliding, stairs, pose.
#include <catch2/catch.hpp>

#include "nav_test_scenes.hpp"
#include "stegnav/sim/agent_body.hpp"

namespace stegnav::sim {
namespace {

using nav_test::at;
using nav_test::open_room;

// walls at x = +-3, z = +-2; habitat-sim's default agent (radius 0.1)
const std::shared_ptr<const NavMesh>& room_navmesh() {
  static const auto navmesh = nav_test::navmesh_for(open_room(6.0f, 4.0f), "room");
  return navmesh;
}

AgentState standing(const Vec3f& p, double yaw_deg = 0.0, double pitch_deg = 0.0) {
  AgentState state;
  state.position_m = p;
  state.yaw_deg = yaw_deg;
  state.pitch_deg = pitch_deg;
  return state;
}

}  // namespace

TEST_CASE("agent body: move_forward steps 0.25 m along the heading, on the surface", "[sim]") {
  NavMeshQuery query(room_navmesh());
  AgentBody body(&query, {}, standing(at(0, 0, 0)));
  const float floor_y = body.state().position_m.y();
  CHECK(floor_y == Approx(0.0f).margin(0.21));  // snapped onto the navmesh (voxel tops)
  StepOutcome outcome = body.apply(Action::move_forward);  // yaw 0: along -z
  CHECK(outcome.moved);
  CHECK_FALSE(outcome.collided);
  CHECK(body.state().position_m.isApprox(at(0, floor_y, -0.25f), 1e-4f));
  body.apply(Action::turn_left);
  body.apply(Action::turn_left);
  body.apply(Action::turn_left);  // yaw 90: along -x
  outcome = body.apply(Action::move_forward);
  CHECK(outcome.moved);
  CHECK(body.state().position_m.x() == Approx(-0.25f).margin(1e-4));
  CHECK(body.state().position_m.z() == Approx(-0.25f).margin(1e-4));
  CHECK(body.path_length_m() == Approx(0.5).margin(1e-4));
  CHECK(body.step_count() == 5);
  CHECK(body.collision_count() == 0);
  CHECK(query.is_navigable(body.state().position_m));
}

TEST_CASE("agent body: a wall stops a forward step at it, or the body slides along it", "[sim]") {
  NavMeshQuery query(room_navmesh());
  const float edge_x = room_navmesh()->bounds_m().max_m.x();  // ~2.9: the wall at 3 less the radius
  REQUIRE(edge_x == Approx(2.9f).margin(0.06));
  // facing +x (yaw -90) 0.1 m short of the edge: the step ends at the edge
  AgentBody body(&query, {}, standing(at(edge_x - 0.1f, 0, 0.3f), -90.0));
  const StepOutcome outcome = body.apply(Action::move_forward);
  CHECK(outcome.collided);
  CHECK(body.state().position_m.x() == Approx(edge_x).margin(0.02));
  CHECK(body.state().position_m.z() == Approx(0.3f).margin(1e-3));
  CHECK(body.path_length_m() == Approx(0.1).margin(0.02));
  CHECK(body.collision_count() == 1);
  // again: it stays, and collides again
  CHECK(body.apply(Action::move_forward).collided);
  CHECK(body.collision_count() == 2);
  CHECK(body.state().position_m.x() == Approx(edge_x).margin(0.02));

  // an oblique step into the wall: stopped where the step meets it, or slid along it
  AgentBodyConfig sliding;
  sliding.allow_sliding = true;
  AgentBody stops(&query, {}, standing(at(edge_x - 0.1f, 0, 0.3f), -45.0));
  AgentBody slides(&query, sliding, standing(at(edge_x - 0.1f, 0, 0.3f), -45.0));
  CHECK(stops.apply(Action::move_forward).collided);
  CHECK(slides.apply(Action::move_forward).collided);
  // yaw -45 heads along (+x, -z): without sliding it stops 0.1 m on along z
  CHECK(stops.state().position_m.z() == Approx(0.2f).margin(0.02));
  CHECK(slides.state().position_m.z() < stops.state().position_m.z() - 0.05f);  // slid on along -z
  CHECK(slides.state().position_m.x() == Approx(edge_x).margin(0.02));
  // turned away, it walks freely again
  body.apply(Action::turn_left);
  body.apply(Action::turn_left);
  body.apply(Action::turn_left);  // yaw 0
  const StepOutcome free_step = body.apply(Action::move_forward);
  CHECK(free_step.moved);
  CHECK_FALSE(free_step.collided);
}

TEST_CASE("agent body: the feet follow the stairs up to the next storey and the camera follows them", "[sim]") {
  using nav_test::kStairBottom_x_m;
  using nav_test::kStairTop_x_m;
  using nav_test::kStoreyHeight_m;
  const auto navmesh = nav_test::navmesh_for(nav_test::two_storeys(), "stairs");
  NavMeshQuery query(navmesh);
  // at the foot of the stairs, facing -x (yaw 90) up the flight
  AgentBody body(&query, {}, standing(at(kStairBottom_x_m + 0.5f, 0, 0.6f), 90.0));
  float highest = body.state().position_m.y();
  for (int i = 0; i < 32; ++i) {
    body.apply(Action::move_forward);
    highest = std::max(highest, body.state().position_m.y());
  }
  // 8 m along -x: up the 5.4 m flight and 2 m onto the upper floor
  CHECK(body.state().position_m.x() == Approx(kStairBottom_x_m + 0.5f - 8.0f).margin(1e-3));
  CHECK(body.state().position_m.y() == Approx(kStoreyHeight_m).margin(0.21));
  CHECK(highest == Approx(kStoreyHeight_m).margin(0.21));
  CHECK(body.collision_count() == 0);
  CHECK(body.path_length_m() > 8.0 + 0.4);  // the climb counts (the flight: 6.04 m for 5.4 m along x)
  CHECK(body.camera_pose().position_m.y() == Approx(body.state().position_m.y() + 1.5f).margin(1e-4));
  CHECK(body.camera_pose().yaw_deg == 90.0);
}

TEST_CASE("agent body: turns change yaw by 30 degrees, wrapped into -180..180", "[sim]") {
  NavMeshQuery query(room_navmesh());
  AgentBody body(&query, {}, standing(at(0, 0, 0), 170.0));
  const Vec3f start = body.state().position_m;
  body.apply(Action::turn_right);
  CHECK(body.state().yaw_deg == Approx(140.0));
  body.apply(Action::turn_left);
  body.apply(Action::turn_left);
  CHECK(body.state().yaw_deg == Approx(-160.0));  // 200 wrapped
  CHECK(body.state().position_m == start);
  const StepOutcome outcome = body.apply(Action::turn_left);
  CHECK_FALSE(outcome.moved);
  CHECK_FALSE(outcome.collided);
}

TEST_CASE("agent body: look_up and look_down tilt by 30 degrees within the limits", "[sim]") {
  NavMeshQuery query(room_navmesh());
  AgentBodyConfig config;
  config.min_pitch_deg = -60.0;
  AgentBody body(&query, config, standing(at(0, 0, 0)));
  body.apply(Action::look_up);
  CHECK(body.state().pitch_deg == Approx(30.0));
  body.apply(Action::look_up);
  body.apply(Action::look_up);
  body.apply(Action::look_up);
  CHECK(body.state().pitch_deg == Approx(90.0));
  for (int i = 0; i < 6; ++i) body.apply(Action::look_down);
  CHECK(body.state().pitch_deg == Approx(-60.0));
  CHECK(body.camera_pose().pitch_deg == Approx(-60.0));
}

TEST_CASE("agent body: stop and subtask_stop change nothing but the step count", "[sim]") {
  NavMeshQuery query(room_navmesh());
  AgentBody body(&query, {}, standing(at(0.5f, 0, 0.5f), 45.0, 30.0));
  const AgentState before = body.state();
  for (Action action : {Action::stop, Action::subtask_stop}) {
    const StepOutcome outcome = body.apply(action);
    CHECK_FALSE(outcome.moved);
    CHECK_FALSE(outcome.collided);
  }
  CHECK(body.state().position_m == before.position_m);
  CHECK(body.state().yaw_deg == before.yaw_deg);
  CHECK(body.state().pitch_deg == before.pitch_deg);
  CHECK(body.step_count() == 2);
}

TEST_CASE("agent body: a start off the navmesh and a bad config are errors", "[sim]") {
  NavMeshQuery query(room_navmesh());
  // outside the room's walls, and 1.2 m above its floor
  CHECK_THROWS_WITH(AgentBody(&query, {}, standing(at(3.8f, 0, 0))),
                    Catch::StartsWith("agent start (3.8, 0, 0) is not on the navmesh"));
  CHECK_THROWS_WITH(AgentBody(&query, {}, standing(at(0, 1.2f, 0))), Catch::Contains("is not on the navmesh"));
  AgentBodyConfig config;
  config.turn_deg = 0.0;
  CHECK_THROWS_WITH(config.validate(), "body.turn_deg = 0: must be in (0, 180]");
  config = {};
  config.forward_step_m = -1.0;
  CHECK_THROWS_WITH(AgentBody(&query, config, standing(at(0, 0, 0))), "body.forward_step_m = -1: must be in (0, 10]");
}

}  // namespace stegnav::sim
