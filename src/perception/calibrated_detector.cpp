#include "stegnav/perception/calibrated_detector.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

#include "noise_rng.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/geometry.hpp"

namespace stegnav::perception {
namespace {

// streams of the persistent draws (mixed with seed, scene and instance)
constexpr std::uint64_t kTraitStream = 0x7472616974ULL;
constexpr std::uint64_t kCategoryStream = 0x63617465676fULL;
constexpr std::uint64_t kPairStream = 0x70616972ULL;
constexpr std::uint64_t kSpotStream = 0x73706f74ULL;
// per-view streams (instance ids are 32-bit, so no clash)
constexpr std::uint64_t kLabelStream = 1ULL << 40;
constexpr std::uint64_t kShapeStream = 1ULL << 41;
constexpr std::uint64_t kSpotViewStream = 1ULL << 42;

double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

std::uint64_t hash_text(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

int to_px(double deg, double deg_per_px) { return std::max(0, static_cast<int>(std::lround(deg / deg_per_px))); }

Box2i clip(Box2i b, int w, int h) {
  return {std::clamp(b.x0, 0, w), std::clamp(b.y0, 0, h), std::clamp(b.x1, 0, w), std::clamp(b.y1, 0, h)};
}

Box2i grown(const Box2i& b, int margin, int w, int h) {
  return clip({b.x0 - margin, b.y0 - margin, b.x1 + margin, b.y1 + margin}, w, h);
}

// 255 where the instance buffer holds `id`, over `region` (frame pixels)
cv::Mat1b region_mask(const InstanceImage& instance, std::uint32_t id, const Box2i& region) {
  cv::Mat1b m(region.height_px(), region.width_px(), static_cast<std::uint8_t>(0));
  for (int y = region.y0; y < region.y1; ++y) {
    const std::uint32_t* row = instance.pixel(0, y);
    std::uint8_t* out = m.ptr<std::uint8_t>(y - region.y0);
    for (int x = region.x0; x < region.x1; ++x) out[x - region.x0] = row[x] == id ? 255 : 0;
  }
  return m;
}

// the tight box (frame pixels) of the set pixels of m, placed at region's corner
Box2i tight_box(const cv::Mat1b& m, const Box2i& region) {
  const cv::Rect r = cv::boundingRect(m);
  return {region.x0 + r.x, region.y0 + r.y, region.x0 + r.x + r.width, region.y0 + r.y + r.height};
}

// m (over region) seen through `box` (frame pixels), eroded: the detection's mask
Mask crop_mask(const cv::Mat1b& m, const Box2i& region, const Box2i& box, int erode_px) {
  cv::Mat1b crop(box.height_px(), box.width_px(), static_cast<std::uint8_t>(0));
  for (int y = std::max(box.y0, region.y0); y < std::min(box.y1, region.y1); ++y) {
    for (int x = std::max(box.x0, region.x0); x < std::min(box.x1, region.x1); ++x) {
      crop(y - box.y0, x - box.x0) = m(y - region.y0, x - region.x0);
    }
  }
  if (erode_px > 0) {
    const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {2 * erode_px + 1, 2 * erode_px + 1});
    cv::erode(crop, crop, kernel);  // the box edge counts as object (OpenCV's default border)
  }
  Mask mask(box.width_px(), box.height_px());
  for (int y = 0; y < crop.rows; ++y) {
    for (int x = 0; x < crop.cols; ++x) mask.at(x, y) = crop(y, x);
  }
  return mask;
}

bool any_set(const Mask& mask) {
  return std::any_of(mask.values().begin(), mask.values().end(), [](std::uint8_t v) { return v != 0; });
}

// the gap (pixels) between two boxes; 0 when they touch or overlap
int box_gap(const Box2i& a, const Box2i& b) {
  const int gx = std::max({0, a.x0 - b.x1, b.x0 - a.x1});
  const int gy = std::max({0, a.y0 - b.y1, b.y0 - a.y1});
  return std::max(gx, gy);
}

void check_input(const DetectorInput& input) {
  if (input.depth == nullptr || input.instance == nullptr || input.instance_category == nullptr ||
      input.camera == nullptr) {
    throw Error("calibrated detector: input needs depth, instance, instance_category and camera");
  }
  const int w = input.instance->width(), h = input.instance->height();
  if (input.depth->width() != w || input.depth->height() != h) {
    throw Error(cat("calibrated detector: depth is ", input.depth->width(), "x", input.depth->height(),
                    ", instance is ", w, "x", h, ": must match"));
  }
  if (input.camera->intrinsics.width_px != w || input.camera->intrinsics.height_px != h) {
    throw Error(cat("calibrated detector: camera is ", input.camera->intrinsics.width_px, "x",
                    input.camera->intrinsics.height_px, ", instance is ", w, "x", h, ": must match"));
  }
}

}  // namespace

// One detected instance before the merge of touching same-category pairs.
struct CalibratedDetector::Candidate {
  std::uint32_t id = 0;
  std::string category;  // true
  Box2i true_box;
  std::vector<size_t> detections;  // its indices in the output (several when split)
};

CalibratedDetector::CalibratedDetector(CalibratedDetectorConfig config, std::vector<std::string> vocabulary)
    : config_(std::move(config)), vocabulary_(std::move(vocabulary)) {
  config_.validate("calibrated detector", vocabulary_);
  vocabulary_set_.insert(vocabulary_.begin(), vocabulary_.end());
  surfaces_.insert(config_.false_positive_surfaces.begin(), config_.false_positive_surfaces.end());
  for (const auto& [label, weight] : config_.false_positive_labels) {
    if (in_vocabulary(label)) false_positive_labels_.emplace_back(label, weight);
  }
}

InstanceTraits CalibratedDetector::traits(const NoiseKey& key, std::uint32_t instance,
                                          const std::string& category) const {
  NoiseRng rng = NoiseRng::from_hash(mix_keys({key.seed, key.scene, instance, kTraitStream}));
  InstanceTraits t;
  t.logit_offset = config_.instance_sd * rng.normal();
  const double u = rng.uniform();
  const auto row = config_.confusions.find(category);
  if (row != config_.confusions.end()) {
    double cumulative = 0.0;
    for (const auto& [reported, probability] : row->second) {
      cumulative += probability;
      if (u < cumulative) {
        if (vocabulary_set_.count(reported)) t.lookalike = reported;
        break;
      }
    }
  }
  t.bleeds = rng.uniform() < config_.bleed_share;
  t.cut = rng.uniform() < config_.cut_share;
  t.cut_angle_rad = 2.0 * kPi * rng.uniform();
  for (double& b : t.box_bias) b = config_.box_bias_sd * rng.normal();
  return t;
}

double CalibratedDetector::category_offset(std::uint64_t seed, const std::string& category) const {
  return config_.category_sd * NoiseRng::from_hash(mix_keys({seed, hash_text(category), kCategoryStream})).normal();
}

double CalibratedDetector::base_logit(double size_deg, double depth_m) const {
  return config_.size_slope * std::log(size_deg / config_.size_half_deg) -
         config_.depth_slope_per_m * std::max(0.0, depth_m - config_.depth_ref_m);
}

std::vector<Detection> CalibratedDetector::detect(const DetectorInput& input) {
  check_input(input);
  const InstanceImage& instance = *input.instance;
  const int w = instance.width(), h = instance.height();
  const double deg_per_px = input.camera->intrinsics.hfov_deg / w;
  const int erode_px = to_px(config_.erode_deg, deg_per_px);
  const int bleed_px = std::max(1, to_px(config_.bleed_deg, deg_per_px));
  std::vector<Detection> out;
  std::vector<Candidate> candidates;

  pixels_.group(instance, *input.depth);
  for (const InstancePixels& visible : pixels_.instances()) {
    const auto found = input.instance_category->find(InstanceId{visible.id});
    if (found == input.instance_category->end() || !in_vocabulary(found->second)) continue;
    const std::string& category = found->second;
    const double size_deg = std::sqrt(static_cast<double>(visible.area_px)) * deg_per_px;
    if (size_deg < config_.min_size_deg) continue;
    const double depth_m = pixels_.median_depth_m(visible);
    if (!std::isfinite(depth_m)) continue;  // nothing in sensor range
    const InstanceTraits t = traits(input.noise, visible.id, category);
    NoiseRng view(input.noise, visible.id);
    const double logit = base_logit(size_deg, depth_m) + t.logit_offset +
                         category_offset(input.noise.seed, category) + config_.view_sd * view.normal();
    if (view.uniform() >= config_.max_recall * sigmoid(logit)) continue;

    NoiseRng label_rng(input.noise, kLabelStream ^ visible.id);
    const bool confused = !t.lookalike.empty() && label_rng.uniform() < config_.confusion_persistence;
    NoiseRng shape(input.noise, kShapeStream ^ visible.id);
    const Box2i region = grown(visible.box, t.bleeds ? bleed_px : 0, w, h);
    const cv::Mat1b whole = region_mask(instance, visible.id, region);

    // the pieces an occluded instance falls into, when it is reported so
    std::vector<cv::Mat1b> pieces;
    if (shape.uniform() < config_.split_probability && visible.area_px >= 16) {
      cv::Mat labels, stats, centroids;
      const int n = cv::connectedComponentsWithStats(whole, labels, stats, centroids, 8, CV_32S);
      for (int k = 1; k < n; ++k) {
        if (stats.at<int>(k, cv::CC_STAT_AREA) >= config_.split_min_share * visible.area_px) {
          pieces.push_back(labels == k);
        }
      }
      if (pieces.size() < 2) pieces.clear();
    }
    if (pieces.empty()) pieces.push_back(whole);

    Candidate candidate{visible.id, category, visible.box, {}};
    for (cv::Mat1b& piece : pieces) {
      if (t.bleeds) {
        // the mask takes in the vocabulary objects that touch it
        cv::Mat1b grown_mask;
        cv::dilate(piece, grown_mask, cv::getStructuringElement(cv::MORPH_RECT, {2 * bleed_px + 1, 2 * bleed_px + 1}));
        for (int y = region.y0; y < region.y1; ++y) {
          for (int x = region.x0; x < region.x1; ++x) {
            const std::uint32_t other = instance.at(x, y);
            if (other == 0 || other == visible.id || grown_mask(y - region.y0, x - region.x0) == 0) continue;
            const auto c = input.instance_category->find(InstanceId{other});
            if (c != input.instance_category->end() && in_vocabulary(c->second)) piece(y - region.y0, x - region.x0) = 255;
          }
        }
      }
      if (t.cut) {
        // keep cut_keep of the piece along a fixed direction, as an occluder would
        const double dx = std::cos(t.cut_angle_rad), dy = std::sin(t.cut_angle_rad);
        double lo = 1e30, hi = -1e30;
        for (int y = 0; y < piece.rows; ++y) {
          for (int x = 0; x < piece.cols; ++x) {
            if (piece(y, x) == 0) continue;
            lo = std::min(lo, dx * x + dy * y);
            hi = std::max(hi, dx * x + dy * y);
          }
        }
        const double limit = lo + config_.cut_keep * (hi - lo);
        for (int y = 0; y < piece.rows; ++y) {
          for (int x = 0; x < piece.cols; ++x) {
            if (dx * x + dy * y > limit) piece(y, x) = 0;
          }
        }
      }
      if (cv::countNonZero(piece) == 0) continue;
      const Box2i tight = tight_box(piece, region);
      const double bw = tight.width_px(), bh = tight.height_px();
      const auto edge = [&](int value, double bias, double side) {
        return value + static_cast<int>(std::lround((bias + config_.box_jitter_sd * shape.normal()) * side));
      };
      Box2i box{edge(tight.x0, t.box_bias[0], bw), edge(tight.y0, t.box_bias[1], bh), edge(tight.x1, t.box_bias[2], bw),
                edge(tight.y1, t.box_bias[3], bh)};
      box = clip(box, w, h);
      if (box.x1 <= box.x0) box = {std::clamp(tight.x0, 0, w - 1), box.y0, std::clamp(tight.x0, 0, w - 1) + 1, box.y1};
      if (box.y1 <= box.y0) box = {box.x0, std::clamp(tight.y0, 0, h - 1), box.x1, std::clamp(tight.y0, 0, h - 1) + 1};
      Detection detection;
      detection.category = confused ? t.lookalike : category;
      detection.box = box;
      detection.mask = crop_mask(piece, region, box, erode_px);
      if (!any_set(detection.mask)) continue;  // eroded away
      const double score = config_.confidence_offset + config_.confidence_scale * logit +
                           config_.confidence_sd * shape.normal();
      detection.confidence =
          static_cast<float>(std::clamp(sigmoid(score) * (confused ? config_.confused_confidence_scale : 1.0), 0.01, 1.0));
      candidate.detections.push_back(out.size());
      out.push_back(std::move(detection));
    }
    if (!candidate.detections.empty()) candidates.push_back(std::move(candidate));
  }

  // two touching instances of one category, each seen whole, may come out as one
  const int touch_px = to_px(config_.touch_deg, deg_per_px);
  std::vector<bool> dropped(out.size(), false);
  for (size_t i = 0; i < candidates.size(); ++i) {
    for (size_t j = i + 1; j < candidates.size(); ++j) {
      const Candidate& a = candidates[i];
      const Candidate& b = candidates[j];
      if (a.category != b.category || a.detections.size() != 1 || b.detections.size() != 1) continue;
      const size_t da = a.detections[0], db = b.detections[0];
      if (dropped[da] || dropped[db] || box_gap(a.true_box, b.true_box) > touch_px) continue;
      const std::uint64_t lo = std::min(a.id, b.id), hi = std::max(a.id, b.id);
      NoiseRng pair = NoiseRng::from_hash(mix_keys({input.noise.seed, input.noise.scene, lo, hi, kPairStream}));
      if (pair.uniform() >= config_.merge_probability) continue;
      const Detection& first = out[da];
      const Detection& second = out[db];
      Detection merged;
      merged.category = first.confidence >= second.confidence ? first.category : second.category;
      merged.confidence = std::max(first.confidence, second.confidence);
      merged.box = {std::min(first.box.x0, second.box.x0), std::min(first.box.y0, second.box.y0),
                    std::max(first.box.x1, second.box.x1), std::max(first.box.y1, second.box.y1)};
      merged.mask = Mask(merged.box.width_px(), merged.box.height_px());
      for (const Detection* part : {&first, &second}) {
        for (int y = 0; y < part->box.height_px(); ++y) {
          for (int x = 0; x < part->box.width_px(); ++x) {
            if (part->mask.at(x, y)) merged.mask.at(part->box.x0 + x - merged.box.x0, part->box.y0 + y - merged.box.y0) = 255;
          }
        }
      }
      out[da] = std::move(merged);
      dropped[db] = true;
    }
  }
  std::vector<Detection> kept;
  kept.reserve(out.size());
  for (size_t k = 0; k < out.size(); ++k) {
    if (!dropped[k]) kept.push_back(std::move(out[k]));
  }

  add_false_positives(input, deg_per_px, &kept);
  // most confident first, as detectors report (ties keep the order above)
  std::stable_sort(kept.begin(), kept.end(),
                   [](const Detection& a, const Detection& b) { return a.confidence > b.confidence; });
  return kept;
}

void CalibratedDetector::add_false_positives(const DetectorInput& input, double deg_per_px,
                                             std::vector<Detection>* out) const {
  if (config_.false_positive_cell_rate <= 0.0 || surfaces_.empty() || false_positive_labels_.empty()) return;
  const InstanceImage& instance = *input.instance;
  const DepthImage& depth = *input.depth;
  const Camera& camera = *input.camera;
  const int w = instance.width(), h = instance.height();
  const int stride = std::max(1, to_px(config_.false_positive_sample_deg, deg_per_px));
  const Eigen::Matrix3f rotation = camera.R_world_camera();
  const double cell = config_.false_positive_cell_m;
  // Camera::ray_camera's ray, with the focal length computed once
  const float focal = static_cast<float>(camera.intrinsics.focal_px());
  const float cx = 0.5f * static_cast<float>(w), cy = 0.5f * static_cast<float>(h);

  struct Spot {
    std::uint32_t id = 0;
    int samples = 0;
    Box2i box{1 << 30, 1 << 30, -1, -1};
  };
  std::map<std::uint64_t, Spot> spots;  // by key: a deterministic order
  std::uint32_t last_id = 0;
  bool last_surface = false;
  for (int y = stride / 2; y < h; y += stride) {
    for (int x = stride / 2; x < w; x += stride) {
      const std::uint32_t id = instance.at(x, y);
      if (id == 0) continue;
      if (id != last_id) {
        const auto c = input.instance_category->find(InstanceId{id});
        last_surface = c != input.instance_category->end() && surfaces_.count(c->second) > 0;
        last_id = id;
      }
      const float d = depth.at(x, y);
      if (!last_surface || !(d > 0.0f)) continue;
      const Vec3f ray((static_cast<float>(x) + 0.5f - cx) / focal, -(static_cast<float>(y) + 0.5f - cy) / focal, -1.0f);
      const Vec3f world = camera.pose.position_m + rotation * (ray * d);
      const auto index = [&](float v) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / cell))); };
      const std::uint64_t key =
          mix_keys({input.noise.seed, input.noise.scene, index(world.x()), index(world.y()), index(world.z()), id, kSpotStream});
      if (NoiseRng::from_hash(key).uniform() >= config_.false_positive_cell_rate) continue;
      Spot& spot = spots[key];
      spot.id = id;
      ++spot.samples;
      spot.box = {std::min(spot.box.x0, x), std::min(spot.box.y0, y), std::max(spot.box.x1, x + 1), std::max(spot.box.y1, y + 1)};
    }
  }

  double total_weight = 0.0;
  for (const auto& [label, weight] : false_positive_labels_) total_weight += weight;
  for (const auto& [key, spot] : spots) {
    const double size_deg = std::sqrt(static_cast<double>(spot.samples)) * stride * deg_per_px;
    if (size_deg < config_.false_positive_min_size_deg) continue;
    NoiseRng view(input.noise, kSpotViewStream ^ key);
    if (view.uniform() >= config_.false_positive_view_probability) continue;
    // what the spot reads as, and how sure: the spot's own, the same from every view
    NoiseRng own = NoiseRng::from_hash(splitmix64(key));
    double pick = own.uniform() * total_weight;
    std::string label = false_positive_labels_.back().first;
    for (const auto& [name, weight] : false_positive_labels_) {
      if (pick < weight) {
        label = name;
        break;
      }
      pick -= weight;
    }
    const double mean = config_.false_positive_confidence_mean + config_.false_positive_confidence_sd * own.normal();
    Detection detection;
    detection.category = label;
    detection.confidence = static_cast<float>(std::clamp(sigmoid(mean + config_.confidence_sd * view.normal()), 0.01, 1.0));
    const int half = stride / 2;
    detection.box = clip({spot.box.x0 - half, spot.box.y0 - half, spot.box.x1 + stride - 1 - half, spot.box.y1 + stride - 1 - half}, w, h);
    if (detection.box.empty()) continue;
    detection.mask = Mask(detection.box.width_px(), detection.box.height_px());
    for (int y = detection.box.y0; y < detection.box.y1; ++y) {
      for (int x = detection.box.x0; x < detection.box.x1; ++x) {
        if (instance.at(x, y) == spot.id) detection.mask.at(x - detection.box.x0, y - detection.box.y0) = 255;
      }
    }
    if (!any_set(detection.mask)) continue;
    out->push_back(std::move(detection));
  }
}

}  // namespace stegnav::perception
