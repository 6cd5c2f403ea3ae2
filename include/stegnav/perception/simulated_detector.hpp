#pragma once
// The simulated open-vocabulary detector: reads the ground-truth instance
// buffer of a view and reports noisy detections (misses, look-alike
// confusions, false positives, eroded masks, scores) as a YOLO-World + SAM
// pipeline would. The noise model is in docs/perception.md; every draw is a
// function of (NoiseKey, instance), so a run is reproducible and parallel
// workers need no shared state.
#include <set>
#include <string>
#include <vector>

#include "stegnav/core/instance_pixels.hpp"
#include "stegnav/perception/detection.hpp"
#include "stegnav/perception/simulated_detector_config.hpp"

namespace stegnav::perception {

class SimulatedDetector : public Detector {
 public:
  // `vocabulary` is the scene's category list; only its non-structural
  // categories are ever reported.
  SimulatedDetector(SimulatedDetectorConfig config, const std::vector<std::string>& vocabulary);

  // Needs rgb or depth for the frame size, depth, instance and
  // instance_category, all of one size; throws stegnav::Error otherwise.
  std::vector<Detection> detect(const DetectorInput& input) override;

  // Probability that a visible instance of `area_px` pixels at median depth
  // `depth_m` is detected (before the label, mask and score are drawn).
  double detection_probability(double area_px, double depth_m) const;

  const SimulatedDetectorConfig& config() const { return config_; }
  // The categories that can be reported, sorted.
  const std::vector<std::string>& detectable() const { return detectable_; }

 private:
  std::string draw_label(const std::string& category, double u) const;

  SimulatedDetectorConfig config_;
  std::vector<std::string> detectable_;
  std::set<std::string> detectable_set_;
  InstancePixelGroups pixels_;  // detect's buffers
};

}  // namespace stegnav::perception
