#pragma once
// Rendering views for the mapping tests: the simulator draws RGB-D and
// instance ids of a scene, the simulated detector turns them into
// detections, and the result is the View the agent would receive (the
// instance buffer is dropped).
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <unordered_map>

#include "stegnav/core/observation.hpp"
#include "stegnav/perception/simulated_detector.hpp"
#include "stegnav/sim/renderer.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace stegnav::test {

// The yaw that looks from `from` towards `to` on the floor plane.
inline double yaw_towards(const Vec3f& from, const Vec3f& to) {
  return rad_to_deg(std::atan2(-(to.x() - from.x()), -(to.z() - from.z())));
}

// Camera at `position_m` (the optical centre) looking at `target_m`'s
// heading with the given pitch.
inline Camera camera_at(const Vec3f& position_m, const Vec3f& target_m, double pitch_deg, int size_px = 256,
                        double hfov_deg = 90.0) {
  Camera camera;
  camera.intrinsics.width_px = camera.intrinsics.height_px = size_px;
  camera.intrinsics.hfov_deg = hfov_deg;
  camera.pose.position_m = position_m;
  camera.pose.yaw_deg = yaw_towards(position_m, target_m);
  camera.pose.pitch_deg = pitch_deg;
  return camera;
}

// A detector with no misses, no confusions and no false positives (masks
// still eroded), for tests that want every visible object reported.
inline perception::SimulatedDetectorConfig quiet_detector_config() {
  perception::SimulatedDetectorConfig config;
  config.miss_rate = 0.0;
  config.area_half_px = 1.0;
  config.depth_slope_per_m = 0.0;
  config.false_positives_per_view = 0.0;
  config.confidence_sd = 0.0;
  config.confusions.clear();
  return config;
}

class ViewRenderer {
 public:
  ViewRenderer(sim::SceneAssetPtr scene, perception::SimulatedDetectorConfig detector_config)
      : caster_(std::make_shared<const sim::RayCaster>(scene)),
        renderer_(sim::make_renderer(sim::RendererKind::embree, caster_, render_config())),
        detector_(std::move(detector_config), vocabulary(*scene)) {
    for (const sim::SemanticObject& o : scene->semantics.objects()) {
      categories_[perception::InstanceId{o.id}] = o.category;
    }
  }

  // RGB-D and detections of one camera; `noise` picks the detector's draw.
  View view(const Camera& camera, perception::NoiseKey noise = {}) {
    View out;
    out.camera = camera;
    renderer_->render(camera, &frame_);
    perception::DetectorInput input;
    input.rgb = &frame_.rgb;
    input.depth = &frame_.depth;
    input.instance = &frame_.instance;
    input.instance_category = &categories_;
    input.noise = noise;
    out.detections = detector_.detect(input);
    out.rgb = frame_.rgb;
    out.depth = frame_.depth;
    return out;
  }

  // The last rendered frame, ground truth included (for measurements).
  const sim::Frame& frame() const { return frame_; }
  const sim::RayCaster& caster() const { return *caster_; }
  const sim::RayCasterPtr& caster_ptr() const { return caster_; }

 private:
  static sim::RenderConfig render_config() {
    sim::RenderConfig config;
    config.threads = 1;
    return config;
  }
  static std::vector<std::string> vocabulary(const sim::SceneAsset& scene) {
    std::vector<std::string> out;
    for (const sim::SemanticObject& o : scene.semantics.objects()) out.push_back(o.category);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  sim::RayCasterPtr caster_;
  std::unique_ptr<sim::Renderer> renderer_;
  perception::SimulatedDetector detector_;
  std::unordered_map<perception::InstanceId, std::string> categories_;
  sim::Frame frame_;
};

}  // namespace stegnav::test
