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

}  // namespace stegnav::agent
