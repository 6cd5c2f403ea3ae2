#include "stegnav/perception/simulated_detector_config.hpp"

#include <nlohmann/json.hpp>

#include "stegnav/core/config_fields.hpp"

namespace stegnav::perception {

void read_confusion_table(JsonFields* parent, std::map<std::string, std::map<std::string, double>>* table) {
  if (!parent->has("confusions")) {
    parent->object("confusions");  // marks the (absent) key seen
    return;
  }
  JsonFields rows = parent->object("confusions");
  nlohmann::json raw;
  parent->read("confusions", &raw);
  table->clear();
  for (auto it = raw.begin(); it != raw.end(); ++it) {
    JsonFields row = rows.object(it.key().c_str());
    for (auto entry = it->begin(); entry != it->end(); ++entry) {
      double probability = 0.0;
      row.read(entry.key().c_str(), &probability, [](double v) { return v >= 0 && v <= 1; }, "in [0, 1]");
      (*table)[it.key()][entry.key()] = probability;
    }
    row.finish();
  }
}

std::map<std::string, std::map<std::string, double>> SimulatedDetectorConfig::default_confusions() {
  return {
      {"chair", {{"stool", 0.05}, {"armchair", 0.05}}},
      {"stool", {{"chair", 0.1}}},
      {"armchair", {{"chair", 0.1}, {"sofa", 0.05}}},
      {"sofa", {{"bed", 0.05}, {"armchair", 0.05}}},
      {"bed", {{"sofa", 0.05}}},
      {"tv", {{"picture", 0.05}, {"mirror", 0.03}}},
      {"picture", {{"tv", 0.05}, {"mirror", 0.05}}},
      {"mirror", {{"picture", 0.1}, {"tv", 0.03}}},
      {"plant", {{"vase", 0.05}}},
      {"vase", {{"plant", 0.05}}},
      {"table", {{"desk", 0.1}}},
      {"desk", {{"table", 0.1}}},
      {"cabinet", {{"dresser", 0.05}, {"nightstand", 0.05}}},
      {"dresser", {{"cabinet", 0.1}}},
      {"nightstand", {{"cabinet", 0.1}}},
  };
}

void SimulatedDetectorConfig::validate(const std::string& where) const {
  const auto require = [&](bool ok, const char* field, double value, const char* requirement) {
    if (!ok) throw Error(cat(where, ": ", field, " = ", value, ": must be ", requirement));
  };
  require(miss_rate >= 0 && miss_rate <= 1, "miss_rate", miss_rate, "in [0, 1]");
  require(area_half_px > 0, "area_half_px", area_half_px, "> 0");
  require(area_slope >= 0, "area_slope", area_slope, ">= 0");
  require(depth_slope_per_m >= 0, "depth_slope_per_m", depth_slope_per_m, ">= 0");
  require(min_area_px >= 1, "min_area_px", min_area_px, ">= 1");
  require(erode_px >= 0 && erode_px <= 64, "erode_px", erode_px, "in [0, 64]");
  require(confidence_sd >= 0, "confidence_sd", confidence_sd, ">= 0");
  require(confused_confidence_scale >= 0 && confused_confidence_scale <= 1,
          "confused_confidence_scale", confused_confidence_scale, "in [0, 1]");
  require(false_positives_per_view >= 0 && false_positives_per_view <= 100,
          "false_positives_per_view", false_positives_per_view, "in [0, 100]");
  require(false_positive_min_size > 0 && false_positive_min_size <= 1, "false_positive_min_size",
          false_positive_min_size, "in (0, 1]");
  require(false_positive_max_size >= false_positive_min_size && false_positive_max_size <= 1,
          "false_positive_max_size", false_positive_max_size, "in [false_positive_min_size, 1]");
  require(false_positive_confidence_min >= 0 && false_positive_confidence_min <= 1,
          "false_positive_confidence_min", false_positive_confidence_min, "in [0, 1]");
  require(false_positive_confidence_max >= false_positive_confidence_min &&
              false_positive_confidence_max <= 1,
          "false_positive_confidence_max", false_positive_confidence_max,
          "in [false_positive_confidence_min, 1]");
  // "confusions": {"<true>": {"<reported>": probability, ...}, ...}
  for (const auto& [truth, row] : confusions) {
    double sum = 0.0;
    for (const auto& [reported, probability] : row) {
      if (!(probability >= 0 && probability <= 1)) {
        throw Error(cat(where, ": confusions.", truth, ".", reported, " = ", probability, ": must be in [0, 1]"));
      }
      sum += probability;
    }
    if (sum > 1.0 + 1e-9) {
      throw Error(cat(where, ": confusions.", truth, ": probabilities sum to ", sum, ": must be <= 1"));
    }
  }
}

SimulatedDetectorConfig read_simulated_detector_config(JsonFields fields) {
  SimulatedDetectorConfig c;
  read_config_fields(&fields, &c);
  c.validate(fields.section());
  return c;
}

}  // namespace stegnav::perception
