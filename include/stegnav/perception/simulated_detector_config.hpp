#pragma once
// The noise model of the simulated open-vocabulary detector (docs/perception.md):
// a plain struct with a default on every field, read strictly from JSON.
#include <map>
#include <string>
#include <vector>

#include "stegnav/core/json_fields.hpp"

namespace stegnav::perception {

// Reads "confusions": {"<true>": {"<reported>": probability, ...}, ...} from
// `parent` when present: a given table replaces *table whole.
void read_confusion_table(JsonFields* parent, std::map<std::string, std::map<std::string, double>>* table);

struct SimulatedDetectorConfig {
  // detection probability of a visible instance:
  //   p = (1 - miss_rate) * sigmoid(area_slope * ln(area_px / area_half_px)
  //                                 - depth_slope_per_m * (depth_m - depth_ref_m))
  double miss_rate = 0.05;          // share of detections lost regardless of size, [0, 1]
  double area_half_px = 400.0;      // visible area (in pixels) where the logistic is 1/2 at depth_ref_m
  double area_slope = 1.5;          // logistic slope per unit of ln(area), >= 0
  double depth_ref_m = 2.0;         // median depth (in metres) with no depth penalty
  double depth_slope_per_m = 0.5;   // logit lost per metre beyond depth_ref_m, >= 0
  int min_area_px = 20;             // instances smaller than this (in pixels) are never detected
  // masks
  int erode_px = 2;                 // mask erosion radius (in pixels), >= 0
  // confidence = clamp(confidence_base + confidence_gain * p + N(0, confidence_sd), 0.05, 1),
  // times confused_confidence_scale when the label was confused
  double confidence_base = 0.3;     // score of a barely detectable object
  double confidence_gain = 0.6;     // added score at p = 1
  double confidence_sd = 0.05;      // score noise (standard deviation)
  double confused_confidence_scale = 0.8;  // in [0, 1]
  // false positives: Poisson(false_positives_per_view) random boxes a view
  double false_positives_per_view = 0.1;   // mean count, >= 0
  double false_positive_min_size = 0.05;   // box side as a share of the image side, (0, 1]
  double false_positive_max_size = 0.3;    // box side as a share of the image side, [min, 1]
  double false_positive_confidence_min = 0.1;  // scores drawn uniformly in [min, max]
  double false_positive_confidence_max = 0.5;
  // categories never detected nor used as false-positive labels: not a JSON
  // field of its own, make_detector sets it from the detector section's
  // structural_categories (detector_config.hpp)
  std::vector<std::string> structural_categories = {"wall", "floor", "ceiling"};
  // true category -> {reported category -> probability}; each row sums to <= 1
  std::map<std::string, std::map<std::string, double>> confusions = default_confusions();

  static std::map<std::string, std::map<std::string, double>> default_confusions();
  // Throws stegnav::Error naming `where` and the field.
  void validate(const std::string& where) const;
  // The field list: read, written and compared through it (core/config_fields.hpp).
  template <typename Archive>
  void serialize(Archive* a) {
    a->field("miss_rate", &miss_rate);
    a->field("area_half_px", &area_half_px);
    a->field("area_slope", &area_slope);
    a->field("depth_ref_m", &depth_ref_m);
    a->field("depth_slope_per_m", &depth_slope_per_m);
    a->field("min_area_px", &min_area_px);
    a->field("erode_px", &erode_px);
    a->field("confidence_base", &confidence_base);
    a->field("confidence_gain", &confidence_gain);
    a->field("confidence_sd", &confidence_sd);
    a->field("confused_confidence_scale", &confused_confidence_scale);
    a->field("false_positives_per_view", &false_positives_per_view);
    a->field("false_positive_min_size", &false_positive_min_size);
    a->field("false_positive_max_size", &false_positive_max_size);
    a->field("false_positive_confidence_min", &false_positive_confidence_min);
    a->field("false_positive_confidence_max", &false_positive_confidence_max);
    if constexpr (Archive::kReading) {
      read_confusion_table(&a->fields(), &confusions);
    } else {
      a->field("confusions", &confusions);
    }
  }
};

// Reads the fields of `fields` over the defaults; unknown keys are errors.
SimulatedDetectorConfig read_simulated_detector_config(JsonFields fields);

}  // namespace stegnav::perception
