#include "stegnav/perception/detector_config.hpp"

#include <set>

#include "stegnav/core/error.hpp"
#include "stegnav/perception/calibrated_detector.hpp"
#include "stegnav/perception/simulated_detector.hpp"

namespace stegnav::perception {

void DetectorConfig::validate(const std::string& where) const {
  if (vocabulary.empty()) throw Error(cat(where, ": vocabulary: empty"));
  std::set<std::string> seen;
  for (const std::string& category : vocabulary) {
    if (category.empty()) throw Error(cat(where, ": vocabulary: an empty category"));
    if (!seen.insert(category).second) throw Error(cat(where, ": vocabulary: \"", category, "\" twice"));
  }
  for (const std::string& structural : structural_categories) {
    if (seen.count(structural)) {
      throw Error(cat(where, ": vocabulary: \"", structural, "\" is structural (structural_categories)"));
    }
  }
  calibrated.validate(cat(where, ": calibrated"), vocabulary);
  oracle_masks.validate(cat(where, ": oracle_masks"));
}

std::unique_ptr<Detector> make_detector(const DetectorConfig& config) {
  if (config.is_oracle_masks()) {
    SimulatedDetectorConfig oracle = config.oracle_masks;
    oracle.structural_categories = config.structural_categories;
    return std::make_unique<SimulatedDetector>(oracle, config.vocabulary);
  }
  return std::make_unique<CalibratedDetector>(config.calibrated, config.vocabulary);
}

}  // namespace stegnav::perception
