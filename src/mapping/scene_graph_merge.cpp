// Periodic merge of duplicate nodes (SceneGraph::merge_duplicates).
#include <cmath>

#include "stegnav/mapping/scene_graph.hpp"

namespace stegnav::mapping {
namespace {

// b folded into a: boxes united, votes summed, features averaged by
// observations, the better crop kept, the seen-steps span widened
void absorb(ObjectNode* a, const ObjectNode& b) {
  a->box.extend(b.box);
  for (const auto& [category, votes] : b.category_votes) a->category_votes[category] += votes;
  float top = -1.0f;
  for (const auto& [category, votes] : a->category_votes) {
    if (votes > top) {
      top = votes;
      a->category = category;
    }
  }
  if (a->feature.size() == b.feature.size()) {
    double sum = 0.0;
    for (size_t k = 0; k < a->feature.size(); ++k) {
      a->feature[k] = a->observations * a->feature[k] + b.observations * b.feature[k];
      sum += static_cast<double>(a->feature[k]) * a->feature[k];
    }
    if (sum > 0.0) {
      const float scale = static_cast<float>(1.0 / std::sqrt(sum));
      for (float& v : a->feature) v *= scale;
    }
  }
  if (b.best_crop_score > a->best_crop_score) {
    a->best_crop = b.best_crop;
    a->best_crop_score = b.best_crop_score;
  }
  a->observations += b.observations;
  a->first_seen_step = std::min(a->first_seen_step, b.first_seen_step);
  a->last_seen_step = std::max(a->last_seen_step, b.last_seen_step);
}

}  // namespace

int SceneGraph::merge_duplicates() {
  // pairs in id order; a merged node is re-examined against the rest, until
  // no pair qualifies (each merge removes a node, so this ends)
  int merges = 0;
  bool changed = true;
  while (changed) {
    changed = false;
    for (size_t i = 0; i < nodes_.size() && !changed; ++i) {
      for (size_t j = i + 1; j < nodes_.size(); ++j) {
        const ObjectNode& a = nodes_[i];
        const ObjectNode& b = nodes_[j];
        if (a.category != b.category) continue;
        if (overlap(a.box, b.box, config_.box_margin_m) < config_.merge_min_overlap) continue;
        if (perception::cosine_similarity(a.feature, b.feature) < config_.merge_min_similarity) continue;
        // nodes_ is in id order, so i is the older id
        merged_into_[b.id] = a.id;
        absorb(&nodes_[i], b);
        nodes_.erase(nodes_.begin() + static_cast<std::ptrdiff_t>(j));
        ++merges;
        changed = true;
        break;
      }
    }
  }
  return merges;
}

std::optional<ObjectId> SceneGraph::merged_into(ObjectId id) const {
  auto it = merged_into_.find(id);
  if (it == merged_into_.end()) return std::nullopt;
  ObjectId survivor = it->second;
  for (auto next = merged_into_.find(survivor); next != merged_into_.end(); next = merged_into_.find(survivor)) {
    survivor = next->second;
  }
  return survivor;
}

}  // namespace stegnav::mapping
