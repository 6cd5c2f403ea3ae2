#pragma once
// The agent's 3D scene graph (the paper's preliminaries): persistent object
// nodes v_i = (i, c_i, B_i, l_i, f_i, I_i) built from detections lifted with
// depth and pose, associated across views by 3D overlap plus appearance,
// duplicates merged periodically, and edges between nodes within 3.5 m.
// Built only from the agent's views (no ground truth). Method in
// docs/mapping.md ("Scene graph").
#include <cstdint>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "stegnav/core/geometry.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/core/observation.hpp"
#include "stegnav/mapping/back_projection.hpp"
#include "stegnav/perception/appearance.hpp"

namespace stegnav::mapping {

class RoomMap;

// A scene-graph node's persistent id; printed as an integer in prompts.
enum class ObjectId : std::uint32_t {};
inline std::uint32_t to_int(ObjectId id) { return static_cast<std::uint32_t>(id); }
inline std::ostream& operator<<(std::ostream& out, ObjectId id) { return out << to_int(id); }

struct ObjectNode {
  ObjectId id{};                 // persistent; the smaller id survives a merge
  std::string category;          // the category with the most (confidence-weighted) votes
  std::map<std::string, float> category_votes;  // summed detection confidence per reported category
  Box3f box;                     // union of the robust boxes of its detections (world metres)
  std::string room;              // room label (assign_rooms), "" until known
  perception::AppearanceFeature feature;  // running mean of the unit features, re-normalised
  RgbImage best_crop;            // the padded crop of the best view so far
  float best_crop_score = 0.0f;  // visible mask area (in pixels) of that view, halved when cut by the frame
  int observations = 0;          // detections associated with the node
  int first_seen_step = 0;       // step of its first detection
  int last_seen_step = 0;        // step of its latest detection

  Vec3f center() const { return box.center_m(); }
};

struct SceneGraphConfig {
  BackProjectionConfig projection;       // detection pixels -> world points
  perception::AppearanceConfig appearance;  // the per-detection feature (not read from JSON: perception defaults)
  float min_confidence = 0.3f;     // detections below this score are ignored, [0, 1]
  int min_points = 12;             // detections with fewer lifted points are ignored, >= 1
  // association of a detection with a node of the same category:
  float association_radius_m = 2.5f;  // candidates: node centre within this of the detection's, > 0
  float box_margin_m = 0.1f;       // boxes are dilated by this (in metres) before overlap, >= 0
  // geometric overlap = volume(dilated A and dilated B) / volume(smaller dilated box), in [0, 1]
  float min_overlap = 0.2f;        // candidates below this overlap are rejected, [0, 1]
  float appearance_weight = 0.3f;  // score = (1 - w) * overlap + w * cosine similarity, [0, 1]
  float min_score = 0.35f;         // the best candidate joins when its score reaches this, [0, 1]
  // a detection may join a node of another category (a look-alike confusion)
  // when their boxes' IoU (dilated) reaches this; > 1 disables it
  float cross_category_min_iou = 0.5f;
  // periodic merge of duplicates (same category, overlapping, alike):
  int merge_every_steps = 5;       // integrate() merges every this many steps; 0 = never, >= 0
  float merge_min_overlap = 0.5f;  // geometric overlap (as above) of the two nodes, [0, 1]
  // cosine similarity of their features, [0, 1]: a weak veto, since views of
  // one object from other sides differ (measured 0.25 to 0.5 for a plain chair)
  float merge_min_similarity = 0.2f;
  // graph and crops:
  float edge_radius_m = 3.5f;      // nodes whose centres are within this are neighbours, > 0
  float crop_padding = 0.1f;       // the best crop's box grows by this share of its size a side, [0, 1]
  // Throws stegnav::Error naming `where` and the bad field.
  void validate(const std::string& where) const;
  // The field list: read, written and compared through it (core/config_fields.hpp).
  template <typename Archive>
  void serialize(Archive* a) {
    a->section("projection", &projection);
    a->field("min_confidence", &min_confidence);
    a->field("min_points", &min_points);
    a->field("association_radius_m", &association_radius_m);
    a->field("box_margin_m", &box_margin_m);
    a->field("min_overlap", &min_overlap);
    a->field("appearance_weight", &appearance_weight);
    a->field("min_score", &min_score);
    a->field("cross_category_min_iou", &cross_category_min_iou);
    a->field("merge_every_steps", &merge_every_steps);
    a->field("merge_min_overlap", &merge_min_overlap);
    a->field("merge_min_similarity", &merge_min_similarity);
    a->field("edge_radius_m", &edge_radius_m);
    a->field("crop_padding", &crop_padding);
  }
};

// Strict readers (unknown fields are errors naming the file and field).
SceneGraphConfig read_scene_graph_config(JsonFields fields);

// What one detection contributes, after lifting (internal to integrate(),
// public for tests and tools).
struct DetectionEvidence {
  size_t detection = 0;                   // index into the view's detections
  std::string category;
  float confidence = 0.0f;
  Box3f box;                              // robust box of its points
  int point_count = 0;
  perception::AppearanceFeature feature;  // of the masked crop
  int mask_area_px = 0;
  bool cut_by_frame = false;              // the detection box touches the image border
};

class SceneGraph {
 public:
  explicit SceneGraph(SceneGraphConfig config = {});

  // Lifts every detection of the view, associates it with a node or makes a
  // new one; merges duplicates when `step` is a multiple of
  // merge_every_steps (at most once a step). Deterministic: the same views
  // in the same order give the same ids.
  void integrate(const View& view, int step);
  // Joins same-category nodes whose boxes overlap and whose features agree
  // (see SceneGraphConfig), keeping the older id; returns the merges made.
  int merge_duplicates();

  const std::vector<ObjectNode>& nodes() const { return nodes_; }
  // nullptr when no live node has this id (see merged_into for removed ones).
  const ObjectNode* find(ObjectId id) const;
  // The live node a removed id was merged into (following chains), or
  // nothing when the id was never merged away.
  std::optional<ObjectId> merged_into(ObjectId id) const;
  // Nodes whose centres are within edge_radius_m of this one's, nearest
  // first (ties by id); empty for an unknown id.
  std::vector<ObjectId> neighbours(ObjectId id) const;
  // Every edge (a < b) in id order.
  std::vector<std::pair<ObjectId, ObjectId>> edges() const;
  // Sets each node's room label from the room under (or nearest to) its centre.
  void assign_rooms(const RoomMap& rooms);

  const SceneGraphConfig& config() const { return config_; }

  // Scores used by association and merging (public for tests).
  static float overlap(const Box3f& a, const Box3f& b, float margin_m);
  static float iou(const Box3f& a, const Box3f& b, float margin_m);

 private:
  std::vector<DetectionEvidence> lift(const View& view) const;
  // index into nodes_ of the best candidate, or -1
  int associate(const DetectionEvidence& evidence) const;
  void update(ObjectNode* node, const DetectionEvidence& evidence, const View& view, int step) const;

  SceneGraphConfig config_;
  std::vector<ObjectNode> nodes_;  // in id order
  std::uint32_t next_id_ = 1;
  std::map<ObjectId, ObjectId> merged_into_;  // removed id -> the id it joined
  int last_merge_step_ = -1;
};

}  // namespace stegnav::mapping
