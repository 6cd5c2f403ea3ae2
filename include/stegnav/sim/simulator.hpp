#pragma once
// One episode's simulator: an AgentBody on a shared NavMesh plus a renderer
// for its camera. Scene assets (the RayCaster) and the navmesh are shared
// read-only by many simulators in parallel threads; everything that changes
// during an episode (the body, its navmesh query) lives here, so use one
// Simulator per thread.
#include <memory>
#include <optional>

#include "stegnav/core/action.hpp"
#include "stegnav/core/camera.hpp"
#include "stegnav/sim/agent_body.hpp"
#include "stegnav/sim/navmesh.hpp"
#include "stegnav/sim/renderer.hpp"

namespace stegnav::sim {

struct SimulatorConfig {
  CameraIntrinsics camera;                     // the agent's RGB-D camera
  RenderConfig render;                         // depth range, shading, render threads
  AgentBodyConfig body;                        // step, turn and tilt amounts, sensor height
  RendererKind renderer = RendererKind::embree;  // backend for the observations
  // Throws stegnav::Error naming the bad field.
  void validate() const;
};

class Simulator {
 public:
  // Throws stegnav::Error for a bad config.
  Simulator(RayCasterPtr caster, std::shared_ptr<const NavMesh> navmesh, SimulatorConfig config);

  // Places the agent (see AgentBody for what a valid start is) and returns
  // the observation there.
  Frame reset(const AgentState& start);
  // Applies one action and returns the new observation (also after stop).
  Frame step(Action action);
  // The observation from the current pose; the out-parameter form reuses
  // the frame's buffers.
  Frame observe();
  void observe(Frame* out);

  bool started() const { return body_.has_value(); }
  // The body after reset(); calling it before is a bug (checked).
  const AgentBody& body() const;
  const StepOutcome& last_outcome() const { return last_outcome_; }
  Camera camera() const;

  const SimulatorConfig& config() const { return config_; }
  const NavMesh& navmesh() const { return *navmesh_; }
  // The query the body steps with (this simulator's thread only).
  NavMeshQuery& navmesh_query() const { return *query_; }
  const RayCaster& caster() const { return *caster_; }

 private:
  RayCasterPtr caster_;
  std::shared_ptr<const NavMesh> navmesh_;
  SimulatorConfig config_;
  std::unique_ptr<NavMeshQuery> query_;
  std::unique_ptr<Renderer> renderer_;
  std::optional<AgentBody> body_;
  StepOutcome last_outcome_;
};

}  // namespace stegnav::sim
