#pragma once
// Readers of the serialised lines of docs/event_graph.md (private to
// src/vlm): scene-graph nodes (prompt 1), grounding candidates (prompt 2),
// the event graph's sections (prompt 3) and observation captions (prompt 4).
// A line that does not have the documented shape gives nothing.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "offline_prompt.hpp"

namespace stegnav::vlm::offline {

using IdCategory = std::pair<int, std::string>;  // "12 chair"

// "12: chair, bedroom, [7, 15]"
struct SceneNode {
  int id = -1;
  std::string category;
  std::string room;             // normal_room spelling
  std::vector<int> neighbours;  // ids within 3.5 m
};
std::optional<SceneNode> read_scene_node(const std::string& line);

// "Instance 12: chair, room bedroom, position (...), near 7 bed, 15 nightstand"
struct Candidate {
  int id = -1;
  std::string category;
  std::string room;
  std::vector<IdCategory> near;
  const RgbImage* view = nullptr;  // its instance view, when one followed the line
};
std::optional<Candidate> read_candidate(const std::string& line);

// "Object 12: chair, room bedroom, position (...), relevance 0.87, description "...",
//  reachable yes, path cost 3.40 m, image 2"
struct GraphObject {
  int id = -1;
  std::string category;
  std::string room;
  std::optional<double> relevance;
  std::string description;
  std::optional<bool> reachable;     // absent without navigation attributes
  std::optional<double> path_cost_m;  // absent, or inf -> absent with reachable no
  std::optional<int> image;          // Visual Evidence index
};
// "Frontier 3: position (...), reachable yes, path cost 4.20 m, gain 6.30 m2,
//  visited no, anchors [12 chair, 7 bed], image 5"
struct GraphFrontier {
  int id = -1;
  std::optional<bool> reachable;
  std::optional<double> path_cost_m;
  std::optional<double> gain_m2;
  bool visited = false;
  std::vector<IdCategory> anchors;
  std::optional<int> image;
};
// "12 chair -- 7 bed, 1.20 m, image 2"
struct GraphRelation {
  IdCategory a, b;
  double distance_m = 0.0;
};
// "Event 1: Frontier 2, from (...) to (...), travelled 2.60 m, regions [...], outcome reached"
struct GraphEvent {
  std::string target;  // "object", "frontier", "image"
  int target_id = -1;
  std::string outcome;  // lower case
};
// "Anchor 1: chair, modality object, query "...", room bedroom, node 12"
struct GraphAnchor {
  std::string category;
  std::string modality;
  std::string query;
  std::string room;
  std::optional<int> node;  // none -> absent
};
// "Image 2: object 12 chair" (+ the image that followed one of its lines)
struct Evidence {
  int index = -1;
  std::string caption;             // lower case
  const RgbImage* image = nullptr;
};

struct EventGraph {
  std::string target;    // Query Event's target (normal_category)
  std::string modality;  // Query Event's modality ("object", "description", "image")
  std::vector<GraphObject> objects;
  std::vector<GraphFrontier> frontiers;
  std::vector<GraphRelation> relations;
  std::vector<GraphEvent> events;
  std::vector<GraphAnchor> anchors;
  std::vector<Evidence> evidence;  // by Image index, each index once

  const Evidence* evidence_at(int index) const;
};
EventGraph read_event_graph(const PromptText& prompt);

// "Observation 3 (step 12, view 4): detector sees chair 0.91 at 0.82 m, table 0.64 at 1.90 m"
struct SeenLabel {
  std::string category;
  double confidence = 0.0;
  std::optional<double> distance_m;
};
struct Observation {
  int index = -1;
  std::vector<SeenLabel> labels;
  const RgbImage* image = nullptr;
};
std::optional<Observation> read_observation(const std::string& line);

}  // namespace stegnav::vlm::offline
