#pragma once
// The noise model of the calibrated simulated detector (docs/perception.md,
// "Calibrated detector"): errors that persist like a real open-vocabulary
// detector's, probabilities in angles and metres rather than pixels, false
// positives anchored in the scene. A plain struct with a default on every
// field, read strictly from JSON (the "calibrated" section of "detector").
#include <map>
#include <string>
#include <vector>

namespace stegnav::perception {

struct CalibratedDetectorConfig {
  // --- detection: logit = size_slope * ln(size / size_half_deg)
  //                      - depth_slope_per_m * max(0, depth - depth_ref_m)
  //                      + instance offset + category offset + view noise,
  //     p = max_recall * sigmoid(logit); size = the visible pixels' angular
  //     diameter, sqrt(area_px) * hfov / width (in degrees)
  double size_half_deg = 4.5;       // angular size at which the logit is 0 (degrees), > 0
  double size_slope = 2.5;          // logit per unit of ln(size), >= 0
  double depth_ref_m = 3.0;         // median depth (metres) with no depth penalty
  double depth_slope_per_m = 0.3;   // logit lost per metre beyond depth_ref_m, >= 0
  double min_size_deg = 1.0;        // smaller instances are never detected (degrees), >= 0
  double max_recall = 0.97;         // detection probability of a large, near, typical instance, [0, 1]
  double instance_sd = 1.6;         // per instance, drawn once a scene: its detectability (logit), >= 0
  double category_sd = 0.6;         // per category, drawn once a run: how well the text prompt works, >= 0
  double view_sd = 0.5;             // per view: the only independent part (logit), >= 0

  // --- labels: each instance draws once whether it looks like another
  //     category (a row of `confusions`); if so, each view reports that label
  //     with confusion_persistence, else the true label
  std::map<std::string, std::map<std::string, double>> confusions = default_confusions();
  double confusion_persistence = 0.85;  // [0, 1]

  // --- localisation (box edges move by a share of the box's side)
  double box_bias_sd = 0.035;  // per instance (persistent), share of the side, >= 0
  double box_jitter_sd = 0.04; // per view, share of the side, >= 0
  double erode_deg = 0.25;     // mask erosion (degrees; SAM's edge), >= 0
  double bleed_share = 0.15;   // instances whose mask bleeds into what touches them, [0, 1]
  double bleed_deg = 1.5;      // how far it bleeds (degrees), >= 0
  double cut_share = 0.1;      // instances whose mask loses a side (occlusion-like cut), [0, 1]
  double cut_keep = 0.65;      // share of the box kept by a cut, (0, 1]
  // an instance seen in pieces (occluded) comes out as one detection a piece
  // with this probability a view; pieces under split_min_share of its area merge back
  double split_probability = 0.5;   // [0, 1]
  double split_min_share = 0.2;     // [0, 1]
  // two touching instances of one category come out as one (per pair, drawn once)
  double merge_probability = 0.4;   // [0, 1]
  double touch_deg = 0.5;           // boxes this close touch (degrees), >= 0

  // --- confidence = sigmoid(confidence_offset + confidence_scale * logit
  //                 + N(0, confidence_sd)), times confused_confidence_scale
  //                 when the label is a look-alike's
  double confidence_offset = -0.6;
  double confidence_scale = 0.45;   // >= 0
  double confidence_sd = 0.35;      // >= 0
  double confused_confidence_scale = 0.85;  // [0, 1]

  // --- false positives anchored in the scene: the world is cut into cubes
  //     of false_positive_cell_m; a cube on a surface of a
  //     false_positive_surfaces category is, with false_positive_cell_rate
  //     (drawn once a scene), a spot that reads as one label of
  //     false_positive_labels from every view that sees enough of it
  double false_positive_cell_m = 0.5;        // > 0
  double false_positive_cell_rate = 0.04;    // [0, 1]
  std::vector<std::string> false_positive_surfaces = {"wall", "bookshelf", "shelf", "kitchen counter", "cabinet",
                                                      "table", "desk", "dresser", "wardrobe", "tv stand",
                                                      "kitchen cabinet", "sofa", "bed"};
  std::map<std::string, double> false_positive_labels = default_false_positive_labels();  // label -> weight > 0
  double false_positive_view_probability = 0.75;  // a visible spot is reported in a view, [0, 1]
  double false_positive_min_size_deg = 2.0;       // spots seen smaller are not reported, >= 0
  // a spot's confidence logit, drawn once (mean, sd), then per view + N(0, confidence_sd)
  double false_positive_confidence_mean = -1.0;
  double false_positive_confidence_sd = 0.7;      // >= 0
  double false_positive_sample_deg = 2.0;         // pixels sampled this far apart to find spots (degrees), > 0

  static std::map<std::string, std::map<std::string, double>> default_confusions();
  static std::map<std::string, double> default_false_positive_labels();

  // Throws stegnav::Error naming `where` and the field; every category named
  // (confusions, false-positive labels) must be in `vocabulary` or in
  // default_vocabulary() (entries outside `vocabulary` are ignored when
  // detecting: a confusion keeps the true label, a label is never drawn).
  void validate(const std::string& where, const std::vector<std::string>& vocabulary) const;

  // The field list: read, written and compared through it (core/config_fields.hpp).
  template <typename Archive>
  void serialize(Archive* a) {
    a->field("size_half_deg", &size_half_deg);
    a->field("size_slope", &size_slope);
    a->field("depth_ref_m", &depth_ref_m);
    a->field("depth_slope_per_m", &depth_slope_per_m);
    a->field("min_size_deg", &min_size_deg);
    a->field("max_recall", &max_recall);
    a->field("instance_sd", &instance_sd);
    a->field("category_sd", &category_sd);
    a->field("view_sd", &view_sd);
    a->field("confusions", &confusions);
    a->field("confusion_persistence", &confusion_persistence);
    a->field("box_bias_sd", &box_bias_sd);
    a->field("box_jitter_sd", &box_jitter_sd);
    a->field("erode_deg", &erode_deg);
    a->field("bleed_share", &bleed_share);
    a->field("bleed_deg", &bleed_deg);
    a->field("cut_share", &cut_share);
    a->field("cut_keep", &cut_keep);
    a->field("split_probability", &split_probability);
    a->field("split_min_share", &split_min_share);
    a->field("merge_probability", &merge_probability);
    a->field("touch_deg", &touch_deg);
    a->field("confidence_offset", &confidence_offset);
    a->field("confidence_scale", &confidence_scale);
    a->field("confidence_sd", &confidence_sd);
    a->field("confused_confidence_scale", &confused_confidence_scale);
    a->field("false_positive_cell_m", &false_positive_cell_m);
    a->field("false_positive_cell_rate", &false_positive_cell_rate);
    a->field("false_positive_surfaces", &false_positive_surfaces);
    a->field("false_positive_labels", &false_positive_labels);
    a->field("false_positive_view_probability", &false_positive_view_probability);
    a->field("false_positive_min_size_deg", &false_positive_min_size_deg);
    a->field("false_positive_confidence_mean", &false_positive_confidence_mean);
    a->field("false_positive_confidence_sd", &false_positive_confidence_sd);
    a->field("false_positive_sample_deg", &false_positive_sample_deg);
  }
};

}  // namespace stegnav::perception
