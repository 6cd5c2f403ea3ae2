#pragma once
// The evaluation's robot: the agent's Embodiment made of the simulator and
// the detector. It is the one place where ground truth (the instance
// buffer) meets the agent's observations: the simulated detector reads it,
// and the evaluation records which instances were in view (for the error
// analysis); the agent gets RGB-D, pose and detections only.
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <unordered_map>

#include "stegnav/agent/embodiment.hpp"
#include "stegnav/core/instance_pixels.hpp"
#include "stegnav/perception/detection.hpp"
#include "stegnav/sim/simulator.hpp"

namespace stegnav::eval {

struct EmbodimentConfig {
  int max_actions = 500;          // actions a subtask may spend (the protocol's budget), >= 1
  int min_visible_pixels = 150;   // an instance counts as seen from this many pixels on
  double seen_max_depth_m = 3.0;  // ... whose median depth is at most this (in metres)
  // The field list: read, written and compared through it (core/config_fields.hpp).
  template <typename Archive>
  void serialize(Archive* a) {
    a->field("max_actions", &max_actions);
    a->field("min_visible_pixels", &min_visible_pixels);
    a->field("seen_max_depth_m", &seen_max_depth_m);
  }
};

class SimEmbodiment : public agent::Embodiment {
 public:
  // The simulator must be reset() at the episode start; the detector and the
  // category map are the scene's.
  // `caster` renders the look-around views (the simulator's own scene).
  SimEmbodiment(sim::Simulator* simulator, sim::RayCasterPtr caster, perception::Detector* detector,
                const std::unordered_map<perception::InstanceId, std::string>* instance_category,
                EmbodimentConfig config, std::uint64_t seed, std::uint64_t episode_index, std::uint64_t scene_key = 0);

  Observation look_around(int count, double spacing_deg) override;
  Observation execute(Action action) override;
  int actions_left() const override { return config_.max_actions - actions_; }

  // The detector's output on an image rendered from `camera` (a goal image's
  // camera): what the robot's detector would find in the reference image.
  std::vector<Detection> detect_in(const Camera& camera);

  // A new subtask: the action count starts again.
  void begin_subtask();
  int actions() const { return actions_; }  // spent in this subtask
  bool stopped() const { return stopped_; }  // subtask_stop (or stop) issued in this subtask
  long long views_rendered() const { return views_rendered_; }

  // Ground truth, for the error analysis only: instances seen in this
  // subtask and in the episode so far.
  const std::set<std::uint32_t>& seen_this_subtask() const { return seen_subtask_; }
  const std::set<std::uint32_t>& seen_this_episode() const { return seen_episode_; }

 private:
  View make_view(const Camera& camera, const sim::Frame& frame, std::uint32_t view_index);
  void record_seen(const sim::Frame& frame);

  sim::Simulator* simulator_;
  perception::Detector* detector_;
  const std::unordered_map<perception::InstanceId, std::string>* instance_category_;
  EmbodimentConfig config_;
  std::uint64_t seed_;
  std::uint64_t episode_index_;
  std::uint64_t scene_key_;
  std::uint32_t step_counter_ = 0;
  int actions_ = 0;
  bool stopped_ = false;
  long long views_rendered_ = 0;
  std::unique_ptr<sim::Renderer> look_renderer_;
  sim::Frame frame_;
  InstancePixelGroups seen_pixels_;  // record_seen's buffers
  std::set<std::uint32_t> seen_subtask_;
  std::set<std::uint32_t> seen_episode_;
};

}  // namespace stegnav::eval
