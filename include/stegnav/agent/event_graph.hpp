#pragma once
// The spatio-temporal event graph as the navigation prompt shows it (paper
// Sec. "Spatio-Temporal Event-Graph Navigation", appendix "Occupancy-Aware
// Frontier Grounding"): plain rows in the serialisation order, with the
// prompt's integer labels. Composed by the agent each high-level step from
// its maps and memory; serialised by serialize() exactly as
// docs/event_graph.md specifies.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stegnav/agent/prompt_template.hpp"
#include "stegnav/core/geometry.hpp"
#include "stegnav/core/image.hpp"

namespace stegnav::agent {

struct QueryEventRow {
  std::string category;  // target category
  std::string modality;  // "object", "description", "image"
};

struct AgentNodeRow {
  Vec2f position_xz = Vec2f::Zero();  // on the floor plane (in metres)
  double heading_deg = 0.0;
  int step = 0;    // high-level steps taken in this subtask
  int budget = 0;  // B
};

struct ObjectRow {
  int id = 0;  // the scene-graph node id
  std::string category;
  std::string room;
  Vec3f position_m = Vec3f::Zero();   // node centre (world, y up)
  std::optional<double> relevance;    // QIG relevance, or the appearance fallback
  std::string description;            // QIG description ("" = none)
  bool navigation = false;            // OFG: reachability and path cost known
  bool reachable = false;
  double path_cost_m = 0.0;           // geodesic on the agent's map (inf = unreachable)
  int image = 0;                      // 1-based index into the image list, 0 = none
};

struct FrontierRow {
  int id = 0;
  Vec2f position_xz = Vec2f::Zero();
  bool navigation = false;  // OFG attributes present (otherwise position and image only)
  bool reachable = false;
  double path_cost_m = 0.0;
  double gain_m2 = 0.0;
  bool visited = false;
  std::vector<std::pair<int, std::string>> anchors;  // (node id, category), at most 3
  int image = 0;
};

struct RelationRow {
  int a = 0;
  std::string a_category;
  int b = 0;
  std::string b_category;
  double distance_m = 0.0;
  int image = 0;
};

struct RecentEventRow {
  std::string target;  // "Object 12" or "Frontier 3"
  Vec2f from_xz = Vec2f::Zero();
  Vec2f to_xz = Vec2f::Zero();
  double travelled_m = 0.0;
  std::vector<std::string> regions;  // rooms traversed
  std::string outcome;               // "reached", "blocked", "verified", "rejected", ...
};

struct AnchorRow {
  std::string category;
  std::string modality;
  std::string query;       // the historical question
  std::string room;
  std::optional<int> node;  // the live node it re-associated with
};

struct EvidenceImage {
  std::string caption;  // "step 3 view 0", "object 12 chair", "frontier 3"
  RgbImage image;
};

struct EventGraph {
  QueryEventRow query;
  AgentNodeRow agent;
  std::vector<ObjectRow> objects;
  std::vector<FrontierRow> frontiers;
  std::vector<RelationRow> relations;
  bool temporal = false;  // DWM on: the recent-event and anchor sections are shown
  std::vector<RecentEventRow> recent_events;
  std::vector<AnchorRow> anchors;
  std::vector<EvidenceImage> images;  // the ordered image list
};

// <SERIALIZED_EVENT_GRAPH> of the navigation prompt.
std::string serialize(const EventGraph& graph);
// <ORDERED_IMAGE_LIST>: "Image <k>: <caption>" then the image.
std::vector<PromptListItem> image_list(const EventGraph& graph);

// Number formats shared by every prompt: two decimals, "inf" for an
// infinite cost.
std::string fixed2(double value);
std::string position_xzy(const Vec3f& p);  // "(x, z, y)"
std::string position_xz(const Vec2f& p);   // "(x, z)"

}  // namespace stegnav::agent
