#include "stegnav/eval/sim_embodiment.hpp"

#include <algorithm>
#include <vector>

#include "stegnav/core/error.hpp"

namespace stegnav::eval {

SimEmbodiment::SimEmbodiment(sim::Simulator* simulator, sim::RayCasterPtr caster, perception::Detector* detector,
                             const std::unordered_map<perception::InstanceId, std::string>* instance_category,
                             EmbodimentConfig config, std::uint64_t seed, std::uint64_t episode_index,
                             std::uint64_t scene_key)
    : simulator_(simulator), detector_(detector), instance_category_(instance_category), config_(config),
      seed_(seed), episode_index_(episode_index), scene_key_(scene_key) {
  STEGNAV_CHECK(simulator_ != nullptr && detector_ != nullptr && instance_category_ != nullptr,
                "SimEmbodiment needs a simulator, a detector and the category map");
  sim::RenderConfig render = simulator_->config().render;
  render.threads = 1;  // one episode a thread: the batch runner parallelises episodes
  look_renderer_ = sim::make_renderer(simulator_->config().renderer, std::move(caster), render);
}

void SimEmbodiment::begin_subtask() {
  actions_ = 0;
  stopped_ = false;
  seen_subtask_.clear();
}

void SimEmbodiment::record_seen(const sim::Frame& frame) {
  seen_pixels_.group(frame.instance, frame.depth);
  for (const InstancePixels& pixels : seen_pixels_.instances()) {
    if (static_cast<int>(pixels.depth_end - pixels.depth_begin) < config_.min_visible_pixels) continue;
    if (seen_pixels_.median_depth_m(pixels) > config_.seen_max_depth_m) continue;
    seen_subtask_.insert(pixels.id);
    seen_episode_.insert(pixels.id);
  }
}

View SimEmbodiment::make_view(const Camera& camera, const sim::Frame& frame, std::uint32_t view_index) {
  View view;
  view.camera = camera;
  view.rgb = frame.rgb;
  view.depth = frame.depth;
  perception::DetectorInput input;
  input.rgb = &frame.rgb;
  input.depth = &frame.depth;
  input.instance = &frame.instance;
  input.instance_category = instance_category_;
  input.camera = &view.camera;
  input.noise = perception::NoiseKey{seed_, episode_index_, step_counter_, view_index, scene_key_};
  view.detections = detector_->detect(input);
  record_seen(frame);
  ++views_rendered_;
  return view;
}

std::vector<Detection> SimEmbodiment::detect_in(const Camera& camera) {
  sim::Frame frame;
  look_renderer_->render(camera, &frame);
  perception::DetectorInput input;
  input.rgb = &frame.rgb;
  input.depth = &frame.depth;
  input.instance = &frame.instance;
  input.instance_category = instance_category_;
  input.camera = &camera;
  input.noise = perception::NoiseKey{seed_, episode_index_, 0xFFFFFFFFu, 0, scene_key_};
  return detector_->detect(input);
}

Observation SimEmbodiment::look_around(int count, double spacing_deg) {
  STEGNAV_CHECK(count >= 1, "look_around needs at least one view");
  Observation obs;
  const sim::AgentState& state = simulator_->body().state();
  obs.pose = BodyPose{state.position_m, state.yaw_deg};
  ++step_counter_;
  for (int k = 0; k < count; ++k) {
    Camera camera = simulator_->camera();
    camera.pose.yaw_deg = wrap_deg(camera.pose.yaw_deg + k * spacing_deg);
    look_renderer_->render(camera, &frame_);
    obs.views.push_back(make_view(camera, frame_, static_cast<std::uint32_t>(k)));
  }
  return obs;
}

Observation SimEmbodiment::execute(Action action) {
  STEGNAV_CHECK(actions_left() > 0, "the subtask's action budget is spent");
  ++actions_;
  if (action == Action::subtask_stop || action == Action::stop) stopped_ = true;
  frame_ = simulator_->step(action);
  Observation obs;
  const sim::AgentState& state = simulator_->body().state();
  obs.pose = BodyPose{state.position_m, state.yaw_deg};
  obs.collided = simulator_->last_outcome().collided;
  ++step_counter_;
  obs.views.push_back(make_view(simulator_->camera(), frame_, 0));
  return obs;
}

}  // namespace stegnav::eval
