// Composing the event graph of one step: object rows (grounded, recalled,
// frontier anchors) with their navigation edges (OFG), frontier rows,
// relations with images chosen by greedy edge coverage, the dual-window
// memory, and the ordered image list.
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "stegnav/agent/stegnav_agent.hpp"

namespace stegnav::agent {
namespace {

int label_of(mapping::ObjectId id) { return static_cast<int>(mapping::to_int(id)); }

// the index of the view whose heading points most nearly at `target`
size_t facing_view(const StepViews& step, const Vec2f& target) {
  size_t best = 0;
  double best_diff = 1e9;
  for (size_t v = 0; v < step.views.size(); ++v) {
    const Vec3f forward = step.views[v].camera.forward_world();
    const double view_yaw = rad_to_deg(std::atan2(-forward.x(), -forward.z()));
    const Vec2f d = target - xz(step.pose.position_m);
    const double target_yaw = rad_to_deg(std::atan2(-d.x(), -d.y()));
    const double diff = std::abs(wrap_deg(view_yaw - target_yaw));
    if (diff < best_diff) best_diff = diff, best = v;
  }
  return best;
}

}  // namespace

ComposedStep StegnavAgent::compose(const Query& query, const std::vector<GroundedNode>& grounded, int step) const {
  ComposedStep out;
  EventGraph& g = out.graph;
  const mapping::SceneGraph& graph = world_->scene_graph();
  const mapping::GridPlanner& planner = world_->planner();
  g.query = QueryEventRow{query.category, std::string(to_string(query.modality))};
  g.agent = AgentNodeRow{xz(pose_.position_m), pose_.yaw_deg, step, 0};
  g.temporal = config_.ablation.dwm;

  // the current look-around's views come first in the image list
  const auto& steps = world_->recent_steps();
  if (!steps.empty()) {
    const StepViews& latest = steps.back();
    const int views = std::min<int>(static_cast<int>(latest.views.size()), config_.max_evidence_views);
    for (int v = 0; v < views; ++v) {
      // the caption names what the detector found in the view (the robot's own perception)
      const View& view = latest.views[static_cast<size_t>(v)];
      std::string caption = cat("step ", latest.step, " view ", v);
      std::set<std::string> seen;
      for (const Detection& d : view.detections) {
        if (!seen.insert(d.category).second) continue;
        caption += (seen.size() == 1 ? ": detector sees " : ", ") + d.category;
      }
      g.images.push_back(EvidenceImage{caption, view.rgb});
      out.view_of_image[static_cast<int>(g.images.size())] = {static_cast<int>(steps.size()) - 1, v};
    }
  }

  // navigation edge from the agent to a point: reachability and path cost
  auto navigation = [&](const Vec2f& point, bool* reachable, double* cost) {
    const auto cell = planner.nearest_reachable_cell(point, config_.goal_projection_max_m);
    const auto path = cell ? planner.path_cost_m(*cell) : std::nullopt;
    *reachable = path.has_value();
    *cost = path ? *path + (planner.grid().center_xz(*cell) - point).norm() : std::numeric_limits<double>::infinity();
  };

  // object rows: grounded and recalled nodes, then frontier anchors
  std::set<int> shown;
  auto add_object = [&](mapping::ObjectId id, const GroundedNode* grounding) {
    const mapping::ObjectNode* node = graph.find(id);
    if (node == nullptr || shown.count(label_of(id))) return;
    shown.insert(label_of(id));
    ObjectRow row;
    row.id = label_of(id);
    row.category = node->category;
    row.room = node->room.empty() ? "unknown" : node->room;
    row.position_m = node->center();
    if (grounding != nullptr) {
      row.relevance = grounding->relevance;
      row.description = grounding->description;
    }
    if (config_.ablation.ofg) {
      row.navigation = true;
      navigation(xz(node->center()), &row.reachable, &row.path_cost_m);
    }
    // a crop as visual evidence for the grounded target instances
    if (grounding != nullptr && (grounding->query_edge || grounding->recalled || !query.instance_specific()) &&
        !node->best_crop.empty() && g.images.size() < static_cast<size_t>(config_.max_evidence_views + 5)) {
      g.images.push_back(EvidenceImage{cat("object ", row.id, " ", node->category), node->best_crop});
      row.image = static_cast<int>(g.images.size());
    }
    g.objects.push_back(row);
    out.object_of_label[row.id] = id;
  };
  for (const GroundedNode& gn : grounded) add_object(gn.id, &gn);

  // frontier rows
  // labelled by the map's frontier ids, which persist across map updates
  // (mapping/frontiers.hpp): the recent events name the same frontiers
  for (const mapping::Frontier& f : world_->frontiers()) {
    FrontierRow row;
    row.id = f.id.value;
    row.position_xz = f.center_xz_m;
    if (config_.ablation.ofg) {
      row.navigation = true;
      row.reachable = f.reachable;
      row.path_cost_m = f.reachable ? f.path_cost_m : std::numeric_limits<double>::infinity();
      row.gain_m2 = f.gain_m2;
      row.visited = config_.ablation.dwm && short_term_.visited(f.center_xz_m, config_.visited_radius_m);
      // semantic anchors: nearest nodes within the radius on the same island
      if (config_.ablation.scene_graph) {
        std::vector<std::pair<double, mapping::ObjectId>> near;
        for (const mapping::ObjectNode& node : graph.nodes()) {
          const double d = (xz(node.center()) - f.center_xz_m).norm();
          if (d > config_.anchor_radius_m) continue;
          bool reachable = false;
          double cost = 0.0;
          navigation(xz(node.center()), &reachable, &cost);
          if (f.reachable && !reachable) continue;
          near.emplace_back(d, node.id);
        }
        std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) {
          return a.first != b.first ? a.first < b.first : mapping::to_int(a.second) < mapping::to_int(b.second);
        });
        for (size_t i = 0; i < near.size() && static_cast<int>(i) < config_.max_frontier_anchors; ++i) {
          row.anchors.emplace_back(label_of(near[i].second), graph.find(near[i].second)->category);
        }
      }
    }
    if (!steps.empty()) {
      // the facing RGB view of the latest look-around
      row.image = static_cast<int>(facing_view(steps.back(), f.center_xz_m)) + 1;
      if (row.image > static_cast<int>(out.view_of_image.size())) row.image = 0;
    }
    g.frontiers.push_back(row);
    out.frontier_of_label[row.id] = &f;
  }
  // anchors become (compact) object rows too
  for (const FrontierRow& f : g.frontiers) {
    for (const auto& anchor : f.anchors) add_object(static_cast<mapping::ObjectId>(anchor.first), nullptr);
  }

  // relations among the shown nodes; images by greedy coverage of their edges
  std::vector<std::pair<int, int>> edges;
  for (const ObjectRow& row : g.objects) {
    for (mapping::ObjectId other : graph.neighbours(static_cast<mapping::ObjectId>(row.id))) {
      if (label_of(other) > row.id && shown.count(label_of(other))) edges.emplace_back(row.id, label_of(other));
    }
  }
  std::map<std::pair<int, int>, int> edge_image;
  std::set<std::pair<int, int>> uncovered(edges.begin(), edges.end());
  for (int picked = 0; picked < config_.max_relation_images && !uncovered.empty(); ++picked) {
    int best = -1;
    size_t best_cover = 0;
    for (const ObjectRow& row : g.objects) {
      size_t cover = 0;
      for (const auto& e : uncovered) cover += (e.first == row.id || e.second == row.id);
      if (cover > best_cover && !graph.find(static_cast<mapping::ObjectId>(row.id))->best_crop.empty()) {
        best_cover = cover, best = row.id;
      }
    }
    if (best < 0) break;
    int image = 0;
    for (ObjectRow& row : g.objects) {
      if (row.id != best) continue;
      if (row.image == 0) {
        g.images.push_back(EvidenceImage{cat("object ", row.id, " ", row.category),
                                         graph.find(static_cast<mapping::ObjectId>(row.id))->best_crop});
        row.image = static_cast<int>(g.images.size());
      }
      image = row.image;
    }
    for (auto it = uncovered.begin(); it != uncovered.end();) {
      if (it->first == best || it->second == best) {
        edge_image[*it] = image;
        it = uncovered.erase(it);
      } else {
        ++it;
      }
    }
  }
  for (const auto& [a, b] : edges) {
    const mapping::ObjectNode* na = graph.find(static_cast<mapping::ObjectId>(a));
    const mapping::ObjectNode* nb = graph.find(static_cast<mapping::ObjectId>(b));
    const auto image = edge_image.find({a, b});
    g.relations.push_back(RelationRow{a, na->category, b, nb->category, (na->center() - nb->center()).norm(),
                                      image == edge_image.end() ? 0 : image->second});
  }

  // the temporal axis
  if (config_.ablation.dwm) {
    for (const ShortTermEvent& e : short_term_.events()) {
      g.recent_events.push_back(
          RecentEventRow{e.target_label(), e.from_xz, e.to_xz, e.travelled_m, e.regions, e.outcome});
    }
    for (const EventAnchor& a : long_term_.anchors()) {
      AnchorRow row{a.category, std::string(to_string(a.modality)), a.question, a.room.empty() ? "unknown" : a.room,
                    std::nullopt};
      for (const GroundedNode& gn : grounded) {
        if (gn.recalled && a.category == query.category) {
          const mapping::ObjectNode* node = graph.find(gn.id);
          if (node != nullptr && node->category == a.category) row.node = label_of(gn.id);
        }
      }
      g.anchors.push_back(row);
    }
  }
  return out;
}

}  // namespace stegnav::agent
