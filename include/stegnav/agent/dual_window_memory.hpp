#pragma once
// The temporal axis (paper Sec. "Temporal Axis", appendix "Trajectory-Aware
// Dual-Window Memory"): a short-term window of executed decisions with their
// trajectories (cleared at the end of each subtask) and a long-term window
// of verified outcomes (event anchors) kept across the subtasks of an
// episode, re-associated with live scene nodes by id or appearance.
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "stegnav/core/query.hpp"
#include "stegnav/core/geometry.hpp"
#include "stegnav/mapping/scene_graph.hpp"
#include "stegnav/perception/appearance.hpp"

namespace stegnav::agent {

struct ShortTermEvent {
  enum class Target { object, frontier, image };
  Target target = Target::frontier;
  int target_id = 0;                    // node id, frontier id or image index
  std::string category;                 // the node's (or the image goal's) category
  std::vector<std::pair<int, std::string>> anchors;  // a frontier's semantic anchors
  Vec2f goal_xz = Vec2f::Zero();        // where it headed
  Vec2f from_xz = Vec2f::Zero();        // trajectory start
  Vec2f to_xz = Vec2f::Zero();          // trajectory end
  std::vector<Vec2f> trajectory_xz;     // sampled positions (every forward step)
  double travelled_m = 0.0;
  std::vector<std::string> regions;     // rooms traversed, in order, no repeats
  std::string outcome;                  // reached, blocked, verified, rejected, unreachable

  std::string target_label() const;     // "Object 12", "Frontier 3", "Image 2"
};

class ShortTermWindow {
 public:
  explicit ShortTermWindow(int capacity) : capacity_(capacity) {}
  void append(ShortTermEvent event);
  void clear() { events_.clear(); }
  const std::deque<ShortTermEvent>& events() const { return events_; }
  // True when a stored trajectory passed within radius_m of the point.
  bool visited(const Vec2f& point_xz, double radius_m) const;

 private:
  int capacity_;
  std::deque<ShortTermEvent> events_;
};

// A verified outcome a_k: no coordinates, only recall cues.
struct EventAnchor {
  mapping::ObjectId node{};             // the reached instance's node id
  std::string category;
  QueryModality modality = QueryModality::object;
  std::string question;                 // the historical query
  RgbImage reference_image;             // its reference image (image queries)
  perception::AppearanceFeature terminal_feature;  // the node's feature at the terminal observation
  RgbImage terminal_crop;               // the node's best crop then (for the identity verifier)
  std::string room;
};

class LongTermWindow {
 public:
  explicit LongTermWindow(int capacity) : capacity_(capacity) {}
  void add(EventAnchor anchor);  // drops the oldest beyond capacity
  void clear() { anchors_.clear(); }
  const std::deque<EventAnchor>& anchors() const { return anchors_; }

 private:
  int capacity_;
  std::deque<EventAnchor> anchors_;
};

// How an anchor re-associated with the live scene graph.
struct AnchorLink {
  enum class How { exact_id, merged_id, appearance, verifier, none };
  How how = How::none;
  std::optional<mapping::ObjectId> node;
  double similarity = 0.0;  // rho, for appearance / verifier links
};
const char* to_string(AnchorLink::How how);

// May this anchor support the current query? Same category, and an anchor
// made by a category (object) query never validates an instance query.
bool anchor_compatible(const EventAnchor& anchor, const Query& query);

// Decides whether the anchor and a live node are the same physical
// instance when appearance is ambiguous (the identity prompt, prompt 5).
using IdentityVerifier = std::function<bool(const EventAnchor& anchor, const mapping::ObjectNode& node)>;

// Re-associates an anchor with the live scene graph: its id when live, the
// node it was merged into, else the same-category node of highest
// appearance similarity rho: accepted at rho >= accept with consistent room
// labels, rejected at rho <= reject, and in between the verifier decides.
AnchorLink associate_anchor(const EventAnchor& anchor, const mapping::SceneGraph& graph, double accept,
                            double reject, const IdentityVerifier& verifier);

}  // namespace stegnav::agent
