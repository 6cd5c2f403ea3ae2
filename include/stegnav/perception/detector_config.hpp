#pragma once
// The "detector" section of a profile: which simulated detector, its fixed
// vocabulary, and each model's parameters (docs/perception.md).
//
//   "detector": {"model": "calibrated", "vocabulary": [...],
//                "calibrated": {...}, "oracle_masks": {...}}
//
// model "calibrated" (the default) fails as real open-vocabulary detectors
// fail; "oracle-masks" is the earlier detector (true masks, independent
// per-view errors), kept for ablations and labelled as such in every table.
#include <memory>
#include <string>
#include <vector>

#include "stegnav/perception/calibrated_detector_config.hpp"
#include "stegnav/perception/detection.hpp"
#include "stegnav/perception/simulated_detector_config.hpp"

namespace stegnav::perception {

// The default vocabulary: the categories GOAT-Bench's goals use and
// HM3D-Semantics' common raw names, fixed, independent of any scene.
std::vector<std::string> default_vocabulary();

struct DetectorConfig {
  std::string model = "calibrated";  // "calibrated" or "oracle-masks"
  std::vector<std::string> vocabulary = default_vocabulary();
  // the scene's structure (never an object, never in the vocabulary)
  std::vector<std::string> structural_categories = {"wall", "floor", "ceiling"};
  CalibratedDetectorConfig calibrated;
  SimulatedDetectorConfig oracle_masks;

  bool is_oracle_masks() const { return model == "oracle-masks"; }
  // Throws stegnav::Error naming `where` and the field.
  void validate(const std::string& where) const;

  template <typename Archive>
  void serialize(Archive* a) {
    a->field("model", &model, [](const std::string& m) { return m == "calibrated" || m == "oracle-masks"; },
             "\"calibrated\" or \"oracle-masks\"");
    a->field("vocabulary", &vocabulary);
    a->field("structural_categories", &structural_categories);
    a->section("calibrated", &calibrated);
    a->section("oracle_masks", &oracle_masks);
  }
};

// The configured detector. `structural` categories (walls, floors, ...) are
// never reported; the vocabulary is the config's, never the scene's.
std::unique_ptr<Detector> make_detector(const DetectorConfig& config);

}  // namespace stegnav::perception
