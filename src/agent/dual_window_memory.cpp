#include "stegnav/agent/dual_window_memory.hpp"

#include <string>

namespace stegnav::agent {

std::string ShortTermEvent::target_label() const {
  switch (target) {
    case Target::object: return "Object " + std::to_string(target_id);
    case Target::frontier: return "Frontier " + std::to_string(target_id);
    case Target::image: return "Image " + std::to_string(target_id);
  }
  return "";
}

void ShortTermWindow::append(ShortTermEvent event) {
  events_.push_back(std::move(event));
  while (static_cast<int>(events_.size()) > capacity_) events_.pop_front();
}

bool ShortTermWindow::visited(const Vec2f& point_xz, double radius_m) const {
  const float r2 = static_cast<float>(radius_m * radius_m);
  for (const ShortTermEvent& event : events_) {
    if ((event.to_xz - point_xz).squaredNorm() <= r2) return true;
    for (const Vec2f& p : event.trajectory_xz) {
      if ((p - point_xz).squaredNorm() <= r2) return true;
    }
  }
  return false;
}

void LongTermWindow::add(EventAnchor anchor) {
  anchors_.push_back(std::move(anchor));
  while (static_cast<int>(anchors_.size()) > capacity_) anchors_.pop_front();
}

const char* to_string(AnchorLink::How how) {
  switch (how) {
    case AnchorLink::How::exact_id: return "exact_id";
    case AnchorLink::How::merged_id: return "merged_id";
    case AnchorLink::How::appearance: return "appearance";
    case AnchorLink::How::verifier: return "verifier";
    case AnchorLink::How::none: return "none";
  }
  return "none";
}

bool anchor_compatible(const EventAnchor& anchor, const Query& query) {
  if (anchor.category != query.category) return false;
  return !(query.instance_specific() && anchor.modality == QueryModality::object);
}

AnchorLink associate_anchor(const EventAnchor& anchor, const mapping::SceneGraph& graph, double accept,
                            double reject, const IdentityVerifier& verifier) {
  AnchorLink link;
  if (graph.find(anchor.node) != nullptr) {
    link.how = AnchorLink::How::exact_id;
    link.node = anchor.node;
    link.similarity = 1.0;
    return link;
  }
  if (const auto merged = graph.merged_into(anchor.node)) {
    link.how = AnchorLink::How::merged_id;
    link.node = merged;
    link.similarity = 1.0;
    return link;
  }
  const mapping::ObjectNode* best = nullptr;
  double best_rho = -1.0;
  for (const mapping::ObjectNode& node : graph.nodes()) {
    if (node.category != anchor.category || node.feature.empty() || anchor.terminal_feature.empty()) continue;
    const double rho = perception::cosine_similarity(node.feature, anchor.terminal_feature);
    if (rho > best_rho) best_rho = rho, best = &node;
  }
  if (best == nullptr || best_rho <= reject) return link;
  link.similarity = best_rho;
  const bool rooms_consistent = anchor.room.empty() || best->room.empty() || anchor.room == best->room;
  if (best_rho >= accept && rooms_consistent) {
    link.how = AnchorLink::How::appearance;
    link.node = best->id;
  } else if (verifier && verifier(anchor, *best)) {
    link.how = AnchorLink::How::verifier;
    link.node = best->id;
  }
  return link;
}

}  // namespace stegnav::agent
