// The simulator: a body on a shared navmesh, observed through a renderer.
#include <catch2/catch.hpp>

#include <thread>

#include "nav_test_scenes.hpp"
#include "stegnav/sim/simulator.hpp"

namespace stegnav::sim {
namespace {

using nav_test::at;
SimulatorConfig small_camera() {
  SimulatorConfig config;
  config.camera.width_px = 33;
  config.camera.height_px = 25;
  config.render.threads = 1;
  return config;
}

float centre_depth(const Frame& frame) { return frame.depth.at(frame.depth.width() / 2, frame.depth.height() / 2); }

}  // namespace

TEST_CASE("simulator: reset and every step return the new observation", "[sim]") {
  const RayCasterPtr caster = nav_test::load_via_glb(test::make_room(6.0f, 4.0f, 2.5f, 0.1f), "room");
  const auto navmesh = nav_test::navmesh_of(*caster);
  Simulator sim(caster, navmesh, small_camera());
  CHECK_FALSE(sim.started());
  AgentState start;  // at the origin, looking along -z at the wall z = -2
  Frame frame = sim.reset(start);
  REQUIRE(frame.depth.width() == 33);
  REQUIRE(frame.rgb.height() == 25);
  CHECK(centre_depth(frame) == Approx(2.0f).margin(0.02));
  // the feet on the navmesh (within a cell height of the floor), the camera 1.5 m above them
  CHECK(sim.body().state().position_m.y() == Approx(0.0f).margin(0.21));
  CHECK(sim.camera().pose.position_m.isApprox(sim.body().state().position_m + at(0, 1.5f, 0), 1e-4f));

  frame = sim.step(Action::move_forward);
  CHECK(sim.last_outcome().moved);
  CHECK(centre_depth(frame) == Approx(1.75f).margin(0.02));
  frame = sim.step(Action::look_down);
  CHECK(sim.body().state().pitch_deg == Approx(-30.0));
  CHECK(centre_depth(frame) != Approx(1.75f).margin(0.02));
  // walking into the wall: blocked, same view
  sim.step(Action::look_up);
  Frame before = sim.observe();
  for (int i = 0; i < 10; ++i) frame = sim.step(Action::move_forward);
  CHECK(sim.last_outcome().collided);
  CHECK(sim.body().collision_count() >= 1);
  CHECK(frame.depth == sim.observe().depth);
  CHECK(centre_depth(frame) < centre_depth(before));
}

TEST_CASE("simulator: many simulators share one navmesh and caster across threads", "[sim]") {
  const RayCasterPtr caster = nav_test::load_via_glb(test::make_room(6.0f, 4.0f, 2.5f, 0.1f), "room");
  const auto navmesh = nav_test::navmesh_of(*caster);
  std::vector<float> depth(4, 0.0f);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      Simulator sim(caster, navmesh, small_camera());
      sim.reset(AgentState{});
      for (int i = 0; i < t; ++i) sim.step(Action::move_forward);
      depth[t] = centre_depth(sim.observe());
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (int t = 0; t < 4; ++t) CHECK(depth[t] == Approx(2.0f - 0.25f * t).margin(0.02));
}

TEST_CASE("simulator: a bad config is an error naming the field", "[sim]") {
  const RayCasterPtr caster = nav_test::load_via_glb(test::make_room(3.0f, 3.0f, 2.5f, 0.1f), "room");
  const auto navmesh = nav_test::navmesh_of(*caster);
  SimulatorConfig config = small_camera();
  config.camera.hfov_deg = 0.0;
  CHECK_THROWS_WITH(Simulator(caster, navmesh, config), "camera.hfov_deg = 0: must be in (0, 180)");
  config = small_camera();
  config.body.tilt_deg = 100.0;
  CHECK_THROWS_WITH(Simulator(caster, navmesh, config), "body.tilt_deg = 100: must be in (0, 90]");
}

}  // namespace stegnav::sim
