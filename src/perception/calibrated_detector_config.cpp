#include "stegnav/perception/calibrated_detector_config.hpp"

#include <set>

#include "stegnav/core/error.hpp"
#include "stegnav/perception/detector_config.hpp"

namespace stegnav::perception {

// Look-alikes as open-vocabulary detectors confuse them (a prompt list of
// near-synonyms and shapes that read alike: armchair/chair, cabinet/dresser,
// picture/mirror, light switch/outlet); docs/perception.md lists the table.
// Each row sums to well under 1: most instances look like themselves.
std::map<std::string, std::map<std::string, double>> CalibratedDetectorConfig::default_confusions() {
  return {
      {"chair", {{"stool", 0.06}, {"armchair", 0.06}, {"office chair", 0.04}}},
      {"armchair", {{"chair", 0.12}, {"sofa", 0.06}}},
      {"sofa", {{"armchair", 0.06}, {"bed", 0.04}}},
      {"stool", {{"chair", 0.10}, {"table", 0.04}}},
      {"bench", {{"table", 0.06}, {"sofa", 0.05}}},
      {"bed", {{"sofa", 0.05}}},
      {"table", {{"desk", 0.08}, {"coffee table", 0.06}, {"kitchen counter", 0.03}}},
      {"coffee table", {{"table", 0.12}}},
      {"desk", {{"table", 0.12}}},
      {"cabinet", {{"dresser", 0.08}, {"kitchen cabinet", 0.06}, {"nightstand", 0.05}, {"wardrobe", 0.04}}},
      {"dresser", {{"cabinet", 0.10}, {"chest of drawers", 0.08}, {"nightstand", 0.05}}},
      {"nightstand", {{"cabinet", 0.08}, {"dresser", 0.08}, {"table", 0.04}}},
      {"wardrobe", {{"cabinet", 0.10}}},
      {"bookshelf", {{"shelf", 0.12}, {"cabinet", 0.05}}},
      {"kitchen counter", {{"island", 0.08}, {"table", 0.04}, {"cabinet", 0.04}}},
      {"island", {{"kitchen counter", 0.15}, {"table", 0.06}}},
      {"picture", {{"photo", 0.08}, {"tv", 0.05}, {"mirror", 0.05}, {"window", 0.03}}},
      {"mirror", {{"picture", 0.10}, {"window", 0.05}, {"tv", 0.03}}},
      {"tv", {{"picture", 0.06}, {"mirror", 0.03}, {"computer", 0.03}}},
      {"plant", {{"decorative plant", 0.10}, {"vase", 0.05}}},
      {"vase", {{"flower vase", 0.10}, {"bottle", 0.06}, {"plant", 0.05}}},
      {"cup", {{"mug", 0.15}, {"bowl", 0.05}, {"bottle", 0.04}}},
      {"bowl", {{"plate", 0.08}, {"cup", 0.05}}},
      {"bottle", {{"vase", 0.06}, {"cup", 0.04}}},
      {"lamp", {{"table lamp", 0.10}, {"wall lamp", 0.04}, {"vase", 0.03}}},
      {"wall lamp", {{"lamp", 0.10}, {"light switch", 0.03}}},
      {"pillow", {{"cushion", 0.15}, {"towel", 0.04}}},
      {"towel", {{"pillow", 0.04}, {"curtain", 0.04}}},
      {"microwave", {{"oven", 0.08}, {"tv", 0.03}, {"toaster", 0.03}}},
      {"refrigerator", {{"cabinet", 0.05}, {"wardrobe", 0.03}}},
      {"stove", {{"oven", 0.10}, {"kitchen counter", 0.04}}},
      {"dishwasher", {{"cabinet", 0.06}, {"washing machine", 0.05}, {"oven", 0.04}}},
      {"washing machine", {{"dishwasher", 0.06}}},
      {"coffee machine", {{"kettle", 0.06}, {"toaster", 0.05}, {"microwave", 0.03}}},
      {"toaster", {{"microwave", 0.05}, {"coffee machine", 0.05}}},
      {"kettle", {{"coffee machine", 0.05}, {"bottle", 0.04}}},
      {"sink", {{"bathtub", 0.03}, {"toilet", 0.03}}},
      {"toilet", {{"sink", 0.04}}},
      {"bathtub", {{"sink", 0.04}}},
      {"box", {{"basket", 0.06}, {"book", 0.05}, {"cabinet", 0.03}}},
      {"basket", {{"box", 0.08}, {"trashcan", 0.05}}},
      {"trashcan", {{"basket", 0.08}, {"box", 0.04}}},
      {"book", {{"box", 0.06}}},
      {"light switch", {{"outlet", 0.15}, {"thermostat", 0.05}}},
      {"outlet", {{"light switch", 0.15}}},
      {"thermostat", {{"light switch", 0.10}, {"clock", 0.05}}},
      {"clock", {{"picture", 0.05}, {"thermostat", 0.04}}},
      {"shoe", {{"toy", 0.04}}},
      {"toy", {{"box", 0.05}}},
      {"remote control", {{"book", 0.05}, {"box", 0.04}}},
      {"shower dial", {{"light switch", 0.05}, {"thermostat", 0.04}}},
      {"clothes hanger rod", {{"railing", 0.08}}},
      {"railing", {{"clothes hanger rod", 0.03}}},
      {"candle", {{"bottle", 0.05}, {"vase", 0.04}}},
      {"curtain", {{"towel", 0.05}}},
      {"piano", {{"table", 0.05}, {"cabinet", 0.05}}},
  };
}

// What a patch of wall or a cluttered shelf reads as (weights, not
// probabilities: normalised over the list).
std::map<std::string, double> CalibratedDetectorConfig::default_false_positive_labels() {
  return {{"picture", 0.25}, {"plant", 0.12}, {"book", 0.10}, {"box", 0.10}, {"mirror", 0.08}, {"tv", 0.06},
          {"vase", 0.06},    {"clock", 0.05}, {"lamp", 0.05}, {"window", 0.05}, {"door", 0.04}, {"cabinet", 0.04}};
}

void CalibratedDetectorConfig::validate(const std::string& where, const std::vector<std::string>& vocabulary) const {
  const auto require = [&](bool ok, const char* field, double value, const char* requirement) {
    if (!ok) throw Error(cat(where, ": ", field, " = ", value, ": must be ", requirement));
  };
  const auto unit = [](double v) { return v >= 0 && v <= 1; };
  require(size_half_deg > 0, "size_half_deg", size_half_deg, "> 0");
  require(size_slope >= 0, "size_slope", size_slope, ">= 0");
  require(depth_slope_per_m >= 0, "depth_slope_per_m", depth_slope_per_m, ">= 0");
  require(min_size_deg >= 0, "min_size_deg", min_size_deg, ">= 0");
  require(unit(max_recall), "max_recall", max_recall, "in [0, 1]");
  require(instance_sd >= 0, "instance_sd", instance_sd, ">= 0");
  require(category_sd >= 0, "category_sd", category_sd, ">= 0");
  require(view_sd >= 0, "view_sd", view_sd, ">= 0");
  require(unit(confusion_persistence), "confusion_persistence", confusion_persistence, "in [0, 1]");
  require(box_bias_sd >= 0, "box_bias_sd", box_bias_sd, ">= 0");
  require(box_jitter_sd >= 0, "box_jitter_sd", box_jitter_sd, ">= 0");
  require(erode_deg >= 0, "erode_deg", erode_deg, ">= 0");
  require(unit(bleed_share), "bleed_share", bleed_share, "in [0, 1]");
  require(bleed_deg >= 0, "bleed_deg", bleed_deg, ">= 0");
  require(unit(cut_share), "cut_share", cut_share, "in [0, 1]");
  require(cut_keep > 0 && cut_keep <= 1, "cut_keep", cut_keep, "in (0, 1]");
  require(unit(split_probability), "split_probability", split_probability, "in [0, 1]");
  require(unit(split_min_share), "split_min_share", split_min_share, "in [0, 1]");
  require(unit(merge_probability), "merge_probability", merge_probability, "in [0, 1]");
  require(touch_deg >= 0, "touch_deg", touch_deg, ">= 0");
  require(confidence_scale >= 0, "confidence_scale", confidence_scale, ">= 0");
  require(confidence_sd >= 0, "confidence_sd", confidence_sd, ">= 0");
  require(unit(confused_confidence_scale), "confused_confidence_scale", confused_confidence_scale, "in [0, 1]");
  require(false_positive_cell_m > 0, "false_positive_cell_m", false_positive_cell_m, "> 0");
  require(unit(false_positive_cell_rate), "false_positive_cell_rate", false_positive_cell_rate, "in [0, 1]");
  require(unit(false_positive_view_probability), "false_positive_view_probability", false_positive_view_probability,
          "in [0, 1]");
  require(false_positive_min_size_deg >= 0, "false_positive_min_size_deg", false_positive_min_size_deg, ">= 0");
  require(false_positive_confidence_sd >= 0, "false_positive_confidence_sd", false_positive_confidence_sd, ">= 0");
  require(false_positive_sample_deg > 0, "false_positive_sample_deg", false_positive_sample_deg, "> 0");

  // a name of the vocabulary or of the default one (an entry outside the
  // configured vocabulary is ignored when detecting; a typo is an error)
  std::set<std::string> known(vocabulary.begin(), vocabulary.end());
  for (const std::string& category : default_vocabulary()) known.insert(category);
  const auto in_vocabulary = [&](const std::string& field, const std::string& category) {
    if (known.count(category) == 0) {
      throw Error(cat(where, ": ", field, ": \"", category,
                      "\" is not a known category (neither in the vocabulary nor in the default one)"));
    }
  };
  for (const auto& [truth, row] : confusions) {
    in_vocabulary("confusions", truth);
    double sum = 0.0;
    for (const auto& [reported, probability] : row) {
      in_vocabulary(cat("confusions.", truth), reported);
      if (!unit(probability)) {
        throw Error(cat(where, ": confusions.", truth, ".", reported, " = ", probability, ": must be in [0, 1]"));
      }
      sum += probability;
    }
    if (sum > 1.0 + 1e-9) {
      throw Error(cat(where, ": confusions.", truth, ": probabilities sum to ", sum, ": must be <= 1"));
    }
  }
  for (const auto& [label, weight] : false_positive_labels) {
    in_vocabulary("false_positive_labels", label);
    if (!(weight > 0)) throw Error(cat(where, ": false_positive_labels.", label, " = ", weight, ": must be > 0"));
  }
}

}  // namespace stegnav::perception
