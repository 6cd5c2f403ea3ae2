#pragma once
// The calibrated simulated detector (docs/perception.md, "Calibrated
// detector"): reads the ground-truth instance buffer of a view and fails the
// way open-vocabulary detectors (YOLO-World + SAM) fail. Most of its error
// is a trait of the instance, drawn once from (seed, scene, instance): how
// detectable it is, which look-alike label it gets, how its mask fails;
// a small part is drawn per view. False positives are spots of the scene
// (a patch of wall, a cluttered shelf) that read as the same label from
// every view that sees them. Sizes are angles, so every resolution sees the
// same objects with the same probabilities. Every draw is a function of the
// NoiseKey and the instance: reproducible, no shared state.
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "stegnav/core/instance_pixels.hpp"
#include "stegnav/perception/calibrated_detector_config.hpp"
#include "stegnav/perception/detection.hpp"

namespace stegnav::perception {

// An instance's persistent traits (drawn once a scene).
struct InstanceTraits {
  double logit_offset = 0.0;  // detectability, instance_sd x N(0, 1)
  std::string lookalike;      // the label it is confused with, "" = none
  bool bleeds = false;        // its mask takes in what touches it
  bool cut = false;           // its mask loses a side
  double cut_angle_rad = 0.0; // the side kept by a cut (direction in the image)
  double box_bias[4] = {0, 0, 0, 0};  // x0, y0, x1, y1 edge bias, shares of the side
};

class CalibratedDetector : public Detector {
 public:
  // Throws stegnav::Error when the config is invalid for the vocabulary.
  CalibratedDetector(CalibratedDetectorConfig config, std::vector<std::string> vocabulary);

  std::vector<Detection> detect(const DetectorInput& input) override;

  const CalibratedDetectorConfig& config() const { return config_; }
  const std::vector<std::string>& vocabulary() const { return vocabulary_; }
  bool in_vocabulary(const std::string& category) const { return vocabulary_set_.count(category) > 0; }

  InstanceTraits traits(const NoiseKey& key, std::uint32_t instance, const std::string& category) const;
  // the category's offset (drawn once a run, from the seed and its name)
  double category_offset(std::uint64_t seed, const std::string& category) const;
  // the detection logit without the view's noise: size (degrees), median depth (metres)
  double base_logit(double size_deg, double depth_m) const;

 private:
  struct Candidate;
  void add_false_positives(const DetectorInput& input, double deg_per_px, std::vector<Detection>* out) const;

  CalibratedDetectorConfig config_;
  std::vector<std::string> vocabulary_;
  std::set<std::string> vocabulary_set_;
  std::set<std::string> surfaces_;
  std::vector<std::pair<std::string, double>> false_positive_labels_;  // those in the vocabulary
  InstancePixelGroups pixels_;  // detect's buffers
};

}  // namespace stegnav::perception
