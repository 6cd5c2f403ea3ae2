#include "stegnav/perception/simulated_detector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "noise_rng.hpp"

namespace stegnav::perception {
namespace {

// The instance's pixels in `box`, eroded by erode_px. Erosion looks at the
// pixels around the box (inside the frame), and the frame edge counts as
// object, so a truncated object keeps its mask up to the edge.
Mask eroded_mask(const InstanceImage& instance, std::uint32_t id, const Box2i& box, int erode_px) {
  const int x0 = std::max(0, box.x0 - erode_px), y0 = std::max(0, box.y0 - erode_px);
  const int x1 = std::min(instance.width(), box.x1 + erode_px);
  const int y1 = std::min(instance.height(), box.y1 + erode_px);
  cv::Mat padded(y1 - y0, x1 - x0, CV_8UC1);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) padded.at<std::uint8_t>(y - y0, x - x0) = instance.at(x, y) == id ? 255 : 0;
  }
  if (erode_px > 0) {
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {2 * erode_px + 1, 2 * erode_px + 1});
    // border value = 255 (OpenCV's default for erosion): the frame edge is object
    cv::erode(padded, padded, kernel);
  }
  Mask mask(box.width_px(), box.height_px());
  for (int y = box.y0; y < box.y1; ++y) {
    for (int x = box.x0; x < box.x1; ++x) mask.at(x - box.x0, y - box.y0) = padded.at<std::uint8_t>(y - y0, x - x0);
  }
  return mask;
}

bool any_set(const Mask& mask) {
  return std::any_of(mask.values().begin(), mask.values().end(), [](std::uint8_t v) { return v != 0; });
}

float clamp_confidence(double value) { return static_cast<float>(std::clamp(value, 0.05, 1.0)); }

void check_input(const DetectorInput& input) {
  if (input.depth == nullptr || input.instance == nullptr || input.instance_category == nullptr) {
    throw Error("simulated detector: input needs depth, instance and instance_category");
  }
  const int w = input.instance->width(), h = input.instance->height();
  if (input.depth->width() != w || input.depth->height() != h) {
    throw Error(cat("simulated detector: depth is ", input.depth->width(), "x", input.depth->height(),
                    ", instance is ", w, "x", h, ": must match"));
  }
  if (input.rgb != nullptr && !input.rgb->empty() && (input.rgb->width() != w || input.rgb->height() != h)) {
    throw Error(cat("simulated detector: rgb is ", input.rgb->width(), "x", input.rgb->height(),
                    ", instance is ", w, "x", h, ": must match"));
  }
}

// the false-positive stream of a view (instance ids are 32-bit, so no clash)
constexpr std::uint64_t kFalsePositiveStream = 1ULL << 40;

}  // namespace

SimulatedDetector::SimulatedDetector(SimulatedDetectorConfig config,
                                     const std::vector<std::string>& vocabulary)
    : config_(std::move(config)) {
  config_.validate("simulated detector config");
  const std::set<std::string> structural(config_.structural_categories.begin(),
                                         config_.structural_categories.end());
  for (const std::string& category : vocabulary) {
    if (!category.empty() && structural.count(category) == 0) detectable_set_.insert(category);
  }
  detectable_.assign(detectable_set_.begin(), detectable_set_.end());
}

double SimulatedDetector::detection_probability(double area_px, double depth_m) const {
  if (area_px < config_.min_area_px || !std::isfinite(depth_m)) return 0.0;
  const double logit = config_.area_slope * std::log(area_px / config_.area_half_px) -
                       config_.depth_slope_per_m * (depth_m - config_.depth_ref_m);
  return (1.0 - config_.miss_rate) / (1.0 + std::exp(-logit));
}

// walks the confusion row of `category` with one uniform draw; a reported
// category outside the vocabulary keeps the true label
std::string SimulatedDetector::draw_label(const std::string& category, double u) const {
  const auto row = config_.confusions.find(category);
  if (row == config_.confusions.end()) return category;
  double cumulative = 0.0;
  for (const auto& [reported, probability] : row->second) {
    cumulative += probability;
    if (u < cumulative) return detectable_set_.count(reported) != 0 ? reported : category;
  }
  return category;
}

std::vector<Detection> SimulatedDetector::detect(const DetectorInput& input) {
  check_input(input);
  const InstanceImage& instance = *input.instance;
  std::vector<Detection> out;

  // true objects: one noise stream per instance id
  pixels_.group(instance, *input.depth);
  for (const InstancePixels& visible : pixels_.instances()) {
    const std::uint32_t id = visible.id;
    const auto category = input.instance_category->find(InstanceId{id});
    if (category == input.instance_category->end()) continue;
    if (detectable_set_.count(category->second) == 0) continue;  // structural or not in vocabulary
    NoiseRng rng(input.noise, id);
    const double p = detection_probability(visible.area_px, pixels_.median_depth_m(visible));
    if (rng.uniform() >= p) continue;
    Detection detection;
    detection.category = draw_label(category->second, rng.uniform());
    detection.box = visible.box;
    detection.mask = eroded_mask(instance, id, visible.box, config_.erode_px);
    if (!any_set(detection.mask)) continue;  // eroded away: no mask, no detection
    double score = config_.confidence_base + config_.confidence_gain * p +
                   config_.confidence_sd * rng.normal();
    if (detection.category != category->second) score *= config_.confused_confidence_scale;
    detection.confidence = clamp_confidence(score);
    out.push_back(std::move(detection));
  }

  // false positives: random boxes with a random detectable label, full masks
  NoiseRng rng(input.noise, kFalsePositiveStream);
  const int count = detectable_.empty() ? 0 : rng.poisson(config_.false_positives_per_view);
  const int w = instance.width(), h = instance.height();
  for (int i = 0; i < count && w > 0 && h > 0; ++i) {
    const int bw = std::clamp(static_cast<int>(std::lround(
        rng.uniform(config_.false_positive_min_size, config_.false_positive_max_size) * w)), 1, w);
    const int bh = std::clamp(static_cast<int>(std::lround(
        rng.uniform(config_.false_positive_min_size, config_.false_positive_max_size) * h)), 1, h);
    Detection detection;
    detection.box.x0 = std::min(w - bw, static_cast<int>(rng.uniform() * (w - bw + 1)));
    detection.box.y0 = std::min(h - bh, static_cast<int>(rng.uniform() * (h - bh + 1)));
    detection.box.x1 = detection.box.x0 + bw;
    detection.box.y1 = detection.box.y0 + bh;
    const size_t label = std::min(detectable_.size() - 1,
                                  static_cast<size_t>(rng.uniform() * detectable_.size()));
    detection.category = detectable_[label];
    detection.confidence = clamp_confidence(
        rng.uniform(config_.false_positive_confidence_min, config_.false_positive_confidence_max));
    detection.mask = Mask(bw, bh, 255);
    out.push_back(std::move(detection));
  }

  // most confident first, as detectors report (ties keep the order above)
  std::stable_sort(out.begin(), out.end(), [](const Detection& a, const Detection& b) {
    return a.confidence > b.confidence;
  });
  return out;
}

}  // namespace stegnav::perception
