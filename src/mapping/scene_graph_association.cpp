// Lifting detections and associating them with nodes (SceneGraph::integrate).
#include <algorithm>
#include <cmath>

#include "stegnav/mapping/scene_graph.hpp"

namespace stegnav::mapping {
namespace {

Box3f dilated(const Box3f& b, float margin_m) {
  Box3f out = b;
  out.min_m.array() -= margin_m;
  out.max_m.array() += margin_m;
  return out;
}

float volume(const Box3f& b) {
  const Vec3f s = b.size_m();
  return s.x() * s.y() * s.z();
}

float intersection_volume(const Box3f& a, const Box3f& b) {
  const Vec3f lo = a.min_m.cwiseMax(b.min_m), hi = a.max_m.cwiseMin(b.max_m);
  const Vec3f extent = (hi - lo).cwiseMax(Vec3f::Zero());
  return extent.x() * extent.y() * extent.z();
}

// the detection's box padded by `padding` of its size a side, clipped to the frame
RgbImage padded_crop(const RgbImage& rgb, const Box2i& box, float padding) {
  const int pad_x = static_cast<int>(std::round(padding * box.width_px()));
  const int pad_y = static_cast<int>(std::round(padding * box.height_px()));
  const int x0 = std::max(0, box.x0 - pad_x), y0 = std::max(0, box.y0 - pad_y);
  const int x1 = std::min(rgb.width(), box.x1 + pad_x), y1 = std::min(rgb.height(), box.y1 + pad_y);
  if (x1 <= x0 || y1 <= y0) return {};
  RgbImage crop(x1 - x0, y1 - y0);
  for (int y = y0; y < y1; ++y) std::copy_n(rgb.pixel(x0, y), 3 * (x1 - x0), crop.pixel(0, y - y0));
  return crop;
}

void renormalise(perception::AppearanceFeature* f) {
  double sum = 0.0;
  for (float v : *f) sum += static_cast<double>(v) * v;
  if (sum <= 0.0) return;
  const float scale = static_cast<float>(1.0 / std::sqrt(sum));
  for (float& v : *f) v *= scale;
}

}  // namespace

float SceneGraph::overlap(const Box3f& a, const Box3f& b, float margin_m) {
  if (a.empty() || b.empty()) return 0.0f;
  const Box3f da = dilated(a, margin_m), db = dilated(b, margin_m);
  const float smaller = std::min(volume(da), volume(db));
  return smaller > 0.0f ? intersection_volume(da, db) / smaller : 0.0f;
}

float SceneGraph::iou(const Box3f& a, const Box3f& b, float margin_m) {
  if (a.empty() || b.empty()) return 0.0f;
  const Box3f da = dilated(a, margin_m), db = dilated(b, margin_m);
  const float both = intersection_volume(da, db);
  const float either = volume(da) + volume(db) - both;
  return either > 0.0f ? both / either : 0.0f;
}

std::vector<DetectionEvidence> SceneGraph::lift(const View& view) const {
  std::vector<DetectionEvidence> out;
  const int w = view.camera.intrinsics.width_px, h = view.camera.intrinsics.height_px;
  for (size_t k = 0; k < view.detections.size(); ++k) {
    const Detection& detection = view.detections[k];
    if (detection.confidence < config_.min_confidence) continue;
    const DetectionPoints points = back_project_detection(view.camera, view.depth, detection, config_.projection);
    if (static_cast<int>(points.points_m.size()) < config_.min_points) continue;
    DetectionEvidence e;
    e.detection = k;
    e.category = detection.category;
    e.confidence = detection.confidence;
    e.box = robust_box(points.points_m, config_.projection.box_quantile);
    e.point_count = static_cast<int>(points.points_m.size());
    e.feature = perception::compute_appearance(view.rgb, detection.box, &detection.mask, config_.appearance);
    e.mask_area_px = points.mask_area_px;
    e.cut_by_frame = detection.box.x0 <= 0 || detection.box.y0 <= 0 || detection.box.x1 >= w ||
                     detection.box.y1 >= h;
    out.push_back(std::move(e));
  }
  return out;
}

int SceneGraph::associate(const DetectionEvidence& e) const {
  int best = -1;
  float best_score = 0.0f;
  const Vec3f centre = e.box.center_m();
  for (size_t i = 0; i < nodes_.size(); ++i) {
    const ObjectNode& node = nodes_[i];
    if ((node.center() - centre).norm() > config_.association_radius_m) continue;
    // same category: overlap gate; another category: only a near-identical box
    const float geometric = overlap(node.box, e.box, config_.box_margin_m);
    if (node.category == e.category) {
      if (geometric < config_.min_overlap) continue;
    } else if (iou(node.box, e.box, config_.box_margin_m) < config_.cross_category_min_iou) {
      continue;
    }
    const float similarity = perception::cosine_similarity(node.feature, e.feature);
    const float score = (1.0f - config_.appearance_weight) * geometric + config_.appearance_weight * similarity;
    if (score < config_.min_score) continue;
    if (best < 0 || score > best_score) {
      best = static_cast<int>(i);
      best_score = score;
    }
  }
  return best;
}

void SceneGraph::update(ObjectNode* node, const DetectionEvidence& e, const View& view, int step) const {
  const Detection& detection = view.detections[e.detection];
  node->box.extend(e.box);
  // category by confidence-weighted votes (ties: the first by name)
  node->category_votes[e.category] += e.confidence;
  float top = -1.0f;
  for (const auto& [category, votes] : node->category_votes) {
    if (votes > top) {
      top = votes;
      node->category = category;
    }
  }
  // running mean of unit features, re-normalised
  if (node->feature.empty()) {
    node->feature = e.feature;
  } else {
    const float n = static_cast<float>(node->observations);
    for (size_t k = 0; k < node->feature.size(); ++k) node->feature[k] = n * node->feature[k] + e.feature[k];
    renormalise(&node->feature);
  }
  // the best crop: largest visible mask, halved when the frame cuts the object
  const float crop_score = e.mask_area_px * (e.cut_by_frame ? 0.5f : 1.0f);
  if (crop_score > node->best_crop_score) {
    node->best_crop = padded_crop(view.rgb, detection.box, config_.crop_padding);
    node->best_crop_score = crop_score;
  }
  ++node->observations;
  node->last_seen_step = step;
}

void SceneGraph::integrate(const View& view, int step) {
  // every detection of the view is scored against the graph as it was
  // before the view, so two detections of one view never merge each other
  const std::vector<DetectionEvidence> evidence = lift(view);
  std::vector<int> target(evidence.size());
  for (size_t k = 0; k < evidence.size(); ++k) target[k] = associate(evidence[k]);
  for (size_t k = 0; k < evidence.size(); ++k) {
    if (target[k] >= 0) {
      update(&nodes_[target[k]], evidence[k], view, step);
      continue;
    }
    ObjectNode node;
    node.id = ObjectId{next_id_++};
    node.first_seen_step = step;
    update(&node, evidence[k], view, step);
    nodes_.push_back(std::move(node));
  }
  if (config_.merge_every_steps > 0 && step % config_.merge_every_steps == 0 && step != last_merge_step_) {
    last_merge_step_ = step;
    merge_duplicates();
  }
}

}  // namespace stegnav::mapping
