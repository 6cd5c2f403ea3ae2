#include "stegnav/sim/simulator.hpp"

#include "stegnav/core/error.hpp"

namespace stegnav::sim {

void SimulatorConfig::validate() const {
  camera.validate();
  body.validate();
  if (!(render.max_depth_m > render.min_depth_m && render.min_depth_m >= 0.0)) {
    throw Error(cat("render.max_depth_m = ", render.max_depth_m, ": must be greater than render.min_depth_m = ",
                    render.min_depth_m, " (itself >= 0)"));
  }
}

Simulator::Simulator(RayCasterPtr caster, std::shared_ptr<const NavMesh> navmesh, SimulatorConfig config)
    : caster_(std::move(caster)), navmesh_(std::move(navmesh)), config_(std::move(config)) {
  STEGNAV_CHECK(caster_ != nullptr && navmesh_ != nullptr, "simulator needs a ray caster and a navmesh");
  config_.validate();
  query_ = std::make_unique<NavMeshQuery>(navmesh_);
  renderer_ = make_renderer(config_.renderer, caster_, config_.render);
}

const AgentBody& Simulator::body() const {
  STEGNAV_CHECK(body_.has_value(), "Simulator::body() before reset()");
  return *body_;
}

Camera Simulator::camera() const { return Camera{config_.camera, body().camera_pose()}; }

Frame Simulator::reset(const AgentState& start) {
  body_.emplace(query_.get(), config_.body, start);
  last_outcome_ = {};
  return observe();
}

Frame Simulator::step(Action action) {
  STEGNAV_CHECK(body_.has_value(), "Simulator::step() before reset()");
  last_outcome_ = body_->apply(action);
  return observe();
}

Frame Simulator::observe() {
  Frame frame;
  observe(&frame);
  return frame;
}

void Simulator::observe(Frame* out) { renderer_->render(camera(), out); }

}  // namespace stegnav::sim
