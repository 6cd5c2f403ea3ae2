// The agent body: discrete actions, collisions without sliding, pose.
#include <catch2/catch.hpp>

#include "nav_test_scenes.hpp"
#include "stegnav/sim/agent_body.hpp"

namespace stegnav::sim {
namespace {

using nav_test::grid_for;
using nav_test::open_room;

using nav_test::at;
const NavGrid& room_grid() {
  static const auto grid = grid_for(open_room(6.0f, 4.0f), "room");  // walls at x = +-3, z = +-2
  return *grid;
}

AgentState standing(const Vec3f& p, double yaw_deg = 0.0, double pitch_deg = 0.0) {
  AgentState state;
  state.position_m = p;
  state.yaw_deg = yaw_deg;
  state.pitch_deg = pitch_deg;
  return state;
}

}  // namespace

TEST_CASE("agent body: move_forward steps 0.25 m along the heading", "[sim]") {
  AgentBody body(room_grid(), {}, standing(at(0, 0, 0)));
  StepOutcome outcome = body.apply(Action::move_forward);  // yaw 0: along -z
  CHECK(outcome.moved);
  CHECK_FALSE(outcome.collided);
  CHECK(body.state().position_m.isApprox(at(0, 0, -0.25f), 1e-5f));
  body.apply(Action::turn_left);
  body.apply(Action::turn_left);
  body.apply(Action::turn_left);  // yaw 90: along -x
  outcome = body.apply(Action::move_forward);
  CHECK(outcome.moved);
  CHECK(body.state().position_m.x() == Approx(-0.25f).margin(1e-5));
  CHECK(body.state().position_m.z() == Approx(-0.25f).margin(1e-5));
  CHECK(body.path_length_m() == Approx(0.5).margin(1e-5));
  CHECK(body.step_count() == 5);
  CHECK(body.collision_count() == 0);
  CHECK(body.node() == room_grid().node_at(body.state().position_m));
}

TEST_CASE("agent body: a wall blocks a forward step, without sliding", "[sim]") {
  // facing +x (yaw -90) 0.1 m short of the navigable edge at x = 2.8
  AgentBody body(room_grid(), {}, standing(at(2.7f, 0, 0.3f), -90.0));
  const AgentState before = body.state();
  const StepOutcome outcome = body.apply(Action::move_forward);
  CHECK_FALSE(outcome.moved);
  CHECK(outcome.collided);
  CHECK(body.state().position_m == before.position_m);
  CHECK(body.collision_count() == 1);
  CHECK(body.path_length_m() == 0.0);
  // an oblique step into the wall does not slide along it either
  AgentBody oblique(room_grid(), {}, standing(at(2.7f, 0, 0.3f), -60.0));
  CHECK(oblique.apply(Action::move_forward).collided);
  CHECK(oblique.state().position_m == before.position_m);
  // turned away, it walks again
  body.apply(Action::turn_left);
  body.apply(Action::turn_left);
  body.apply(Action::turn_left);  // yaw 0
  CHECK(body.apply(Action::move_forward).moved);
}

TEST_CASE("agent body: turns change yaw by 30 degrees, wrapped into -180..180", "[sim]") {
  AgentBody body(room_grid(), {}, standing(at(0, 0, 0), 170.0));
  body.apply(Action::turn_right);
  CHECK(body.state().yaw_deg == Approx(140.0));
  body.apply(Action::turn_left);
  body.apply(Action::turn_left);
  CHECK(body.state().yaw_deg == Approx(-160.0));  // 200 wrapped
  CHECK(body.state().position_m == at(0, 0, 0));
  const StepOutcome outcome = body.apply(Action::turn_left);
  CHECK_FALSE(outcome.moved);
  CHECK_FALSE(outcome.collided);
}

TEST_CASE("agent body: look_up and look_down tilt by 30 degrees within the limits", "[sim]") {
  AgentBodyConfig config;
  config.min_pitch_deg = -60.0;
  AgentBody body(room_grid(), config, standing(at(0, 0, 0)));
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
  AgentBody body(room_grid(), {}, standing(at(0.5f, 0, 0.5f), 45.0, 30.0));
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

TEST_CASE("agent body: the camera sits sensor_height_m above the feet, which follow the floor", "[sim]") {
  TriangleMesh mesh = open_room(6.0f, 4.0f);
  test::add_box(&mesh, at(0, 0, -2), at(3, 0.05f, 2), test::kRoomFloorMaterial);  // a 5 cm platform at x > 0
  const auto grid = grid_for(mesh, "platform");
  AgentBody body(*grid, {}, standing(at(-0.3f, 0.2f, 0), -90.0));  // feet given 0.2 m high
  CHECK(body.state().position_m.y() == Approx(0.0f).margin(1e-4));  // set onto the floor
  CHECK(body.camera_pose().position_m.isApprox(at(-0.3f, 1.5f, 0), 1e-4f));
  CHECK(body.camera_pose().yaw_deg == -90.0);
  body.apply(Action::move_forward);
  body.apply(Action::move_forward);  // x = 0.2, on the platform
  CHECK(body.state().position_m.x() == Approx(0.2f).margin(1e-5));
  CHECK(body.state().position_m.y() == Approx(0.05f).margin(1e-4));
  CHECK(body.camera_pose().position_m.y() == Approx(1.55f).margin(1e-4));
}

TEST_CASE("agent body: a start off the grid and a bad config are errors", "[sim]") {
  CHECK_THROWS_WITH(AgentBody(room_grid(), {}, standing(at(2.95f, 0, 0))),
                    Catch::StartsWith("room: agent start (2.95, 0, 0) is not on the navigable grid"));
  CHECK_THROWS_WITH(AgentBody(room_grid(), {}, standing(at(0, 1.2f, 0))),
                    Catch::Contains("is not on the navigable grid"));
  AgentBodyConfig config;
  config.turn_deg = 0.0;
  CHECK_THROWS_WITH(config.validate(), "body.turn_deg = 0: must be in (0, 180]");
  config = {};
  config.forward_step_m = -1.0;
  CHECK_THROWS_WITH(AgentBody(room_grid(), config, standing(at(0, 0, 0))),
                    "body.forward_step_m = -1: must be in (0, 10]");
}

}  // namespace stegnav::sim
