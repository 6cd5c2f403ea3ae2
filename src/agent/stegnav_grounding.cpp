// The spatial axis' instance layer: the category prefilter (prompt 1), the
// appearance pre-rank and query-conditioned instance grounding (prompt 2),
// the same-class re-ranking, and the temporal link of long-term anchors
// (with the identity verifier, prompt 5).
#include <algorithm>
#include <set>
#include <sstream>

#include "stegnav/agent/stegnav_agent.hpp"
#include "stegnav/agent/view_geometry.hpp"

namespace stegnav::agent {
namespace {

mapping::ObjectId object_id(int label) { return static_cast<mapping::ObjectId>(static_cast<std::uint32_t>(label)); }
int label_of(mapping::ObjectId id) { return static_cast<int>(mapping::to_int(id)); }

std::string room_or_unknown(const mapping::ObjectNode& node) { return node.room.empty() ? "unknown" : node.room; }

double distance_to_box_xz(const Vec3f& p, const Box3f& box) {
  const float dx = std::max({box.min_m.x() - p.x(), 0.0f, p.x() - box.max_m.x()});
  const float dz = std::max({box.min_m.z() - p.z(), 0.0f, p.z() - box.max_m.z()});
  return std::sqrt(dx * dx + dz * dz);
}

}  // namespace

std::vector<mapping::ObjectId> StegnavAgent::prefilter(const Query& query, DecisionRecord* record) {
  const mapping::SceneGraph& graph = world_->scene_graph();
  std::vector<mapping::ObjectId> kept;
  if (graph.nodes().empty()) return kept;
  bool any = false;
  for (const mapping::ObjectNode& node : graph.nodes()) any |= node.observations >= config_.min_node_observations;
  if (!any) return kept;
  std::ostringstream lines;
  std::set<int> ids;
  for (const mapping::ObjectNode& node : graph.nodes()) {
    if (node.observations < config_.min_node_observations) continue;
    lines << label_of(node.id) << ": " << node.category << ", " << room_or_unknown(node) << ", [";
    const std::vector<mapping::ObjectId> near = graph.neighbours(node.id);
    for (size_t i = 0; i < near.size() && i < 6; ++i) lines << (i ? ", " : "") << label_of(near[i]);
    lines << "]\n";
    ids.insert(label_of(node.id));
  }
  PromptFields fields;
  fields.text["QUESTION"] = query.question();
  fields.text["SCENE_GRAPH"] = lines.str().substr(0, lines.str().size() - 1);
  fields.text["MAX_SELECTED"] = std::to_string(config_.prefilter_max_nodes);
  if (query.modality == QueryModality::image) fields.images["REFERENCE_IMAGE"] = query.reference_image;
  const vlm::VlmRequest request = prompts_.prefilter.fill(fields);
  // fallback: the target category's nodes, then the rest, in id order
  auto fallback = [&] {
    std::vector<int> ranked;
    for (const mapping::ObjectNode& node : graph.nodes()) {
      if (ids.count(label_of(node.id)) && node.category == query.category) ranked.push_back(label_of(node.id));
    }
    for (const mapping::ObjectNode& node : graph.nodes()) {
      if (ids.count(label_of(node.id)) && node.category != query.category) ranked.push_back(label_of(node.id));
    }
    return ranked;
  };
  const auto asked = client_->ask(
      request, [&](std::string_view reply) { return vlm::parse_ranked_ids(reply, ids); }, fallback);
  std::string parsed;
  for (int id : asked.value) {
    if (static_cast<int>(kept.size()) >= config_.prefilter_max_nodes) break;
    kept.push_back(object_id(id));
    parsed += (parsed.empty() ? "" : " ") + std::to_string(id);
  }
  trace_call(record, request, asked.replies, parsed, asked.fell_back);
  return kept;
}

std::vector<GroundedNode> StegnavAgent::ground_instances(const Query& query, DecisionRecord* record) {
  std::vector<GroundedNode> grounded;
  if (!config_.ablation.scene_graph) return grounded;
  const mapping::SceneGraph& graph = world_->scene_graph();
  const std::vector<mapping::ObjectId> kept = prefilter(query, record);
  if (!query.instance_specific() || !config_.ablation.qig) {
    // object queries bypass instance pruning; without QIG every prefiltered
    // node is shown at category level
    for (mapping::ObjectId id : kept) grounded.push_back(GroundedNode{id, std::nullopt, "", false, false});
  } else {
    // appearance pre-rank of the prefiltered same-category nodes (image
    // queries; a description query keeps the prefilter's order: there is no
    // text encoder)
    struct Ranked {
      mapping::ObjectId id;
      double similarity;
    };
    std::vector<Ranked> candidates;
    for (mapping::ObjectId id : kept) {
      const mapping::ObjectNode* node = graph.find(id);
      if (node == nullptr || node->category != query.category) continue;
      double similarity = 0.0;
      if (!reference_feature_.empty() && !node->feature.empty()) {
        similarity = perception::cosine_similarity(reference_feature_, node->feature);
      }
      candidates.push_back(Ranked{id, similarity});
    }
    if (query.modality == QueryModality::image) {
      std::stable_sort(candidates.begin(), candidates.end(),
                       [](const Ranked& a, const Ranked& b) { return a.similarity > b.similarity; });
    }
    if (static_cast<int>(candidates.size()) > config_.grounding_max_candidates) {
      candidates.resize(static_cast<size_t>(config_.grounding_max_candidates));
    }
    if (!candidates.empty()) {
      PromptFields fields;
      fields.text["CLASS"] = query.category;
      fields.text["QUERY_LINE"] = query.modality == QueryModality::description
                                      ? "Language query: " + query.description
                                      : "Reference image:";
      if (query.modality == QueryModality::image) fields.images["REFERENCE_IMAGE"] = query.reference_image;
      std::set<int> ids;
      std::vector<PromptListItem> items;
      for (const Ranked& c : candidates) {
        const mapping::ObjectNode& node = *graph.find(c.id);
        std::ostringstream line;
        line << "Instance " << label_of(node.id) << ": " << node.category << ", room " << room_or_unknown(node)
             << ", position " << position_xzy(node.center()) << ", near ";
        const std::vector<mapping::ObjectId> near = graph.neighbours(node.id);
        if (near.empty()) line << "nothing";
        for (size_t i = 0; i < near.size() && i < 4; ++i) {
          line << (i ? ", " : "") << label_of(near[i]) << " " << graph.find(near[i])->category;
        }
        items.push_back(PromptListItem{line.str(), node.best_crop});
        ids.insert(label_of(node.id));
      }
      fields.lists["CANDIDATES"] = items;
      const vlm::VlmRequest request = prompts_.grounding.fill(fields);
      // fallback: appearance similarity as the relevance
      auto fallback = [&] {
        std::vector<vlm::GroundingScore> scores;
        for (const Ranked& c : candidates) {
          scores.push_back(vlm::GroundingScore{label_of(c.id), std::clamp(c.similarity, 0.0, 1.0),
                                               "appearance similarity"});
        }
        return scores;
      };
      const auto asked = client_->ask(
          request, [&](std::string_view reply) { return vlm::parse_grounding_scores(reply, ids); }, fallback);
      std::vector<vlm::GroundingScore> scores = asked.value;
      std::stable_sort(scores.begin(), scores.end(), [](const vlm::GroundingScore& a, const vlm::GroundingScore& b) {
        return a.relevance > b.relevance;
      });
      std::string parsed;
      for (size_t i = 0; i < scores.size() && static_cast<int>(i) < config_.query_edges; ++i) {
        grounded.push_back(GroundedNode{object_id(scores[i].id), scores[i].relevance, scores[i].description, true,
                                        false});
        parsed += cat(i ? "; " : "", scores[i].id, " ", scores[i].relevance);
      }
      trace_call(record, request, asked.replies, parsed, asked.fell_back);
    }
  }
  // the temporal axis: nodes recalled by long-term anchors
  if (config_.ablation.dwm) {
    for (GroundedNode& recalled : link_long_term(query, record)) {
      bool present = false;
      for (GroundedNode& g : grounded) {
        if (g.id == recalled.id) g.recalled = present = true;
      }
      if (!present) grounded.push_back(recalled);
    }
  }
  return grounded;
}

std::vector<GroundedNode> StegnavAgent::link_long_term(const Query& query, DecisionRecord* record) {
  std::vector<GroundedNode> recalled;
  const mapping::SceneGraph& graph = world_->scene_graph();
  // the identity prompt (prompt 5): two goals, each a question and an image
  auto same_instance = [&](const std::string& old_query, const RgbImage& old_image, const std::string& new_query,
                           const RgbImage& new_image) {
    PromptFields fields;
    fields.text["OLD_QUERY"] = old_query;
    fields.text["NEW_QUERY"] = new_query;
    fields.images["OLD_REFERENCE_IMAGE"] = old_image;
    fields.images["NEW_REFERENCE_IMAGE"] = new_image;
    const vlm::VlmRequest request = prompts_.identity.fill(fields);
    const auto asked = client_->ask(request, [](std::string_view reply) { return vlm::parse_yes_no(reply); },
                                    [] { return false; });
    trace_call(record, request, asked.replies, asked.value ? "Yes" : "No", asked.fell_back);
    return asked.value;
  };
  for (const EventAnchor& anchor : long_term_.anchors()) {
    if (!anchor_compatible(anchor, query)) continue;
    if (query.instance_specific()) {
      // is the current query the anchor's instance? identical questions and
      // images are; otherwise the identity verifier decides
      const bool identical = anchor.question == query.question() &&
                             (query.reference_image.empty() || anchor.reference_image == query.reference_image);
      if (!identical && !same_instance(anchor.question, anchor.reference_image, query.question(), query.reference_image)) {
        continue;
      }
    }
    // ambiguous appearance: the verifier compares the anchor's terminal view with the node's
    const IdentityVerifier verifier = [&](const EventAnchor& a, const mapping::ObjectNode& node) {
      return same_instance(a.question, a.terminal_crop,
                           cat("the ", node.category, " seen in ", node.room.empty() ? "unknown" : node.room),
                           node.best_crop);
    };
    const AnchorLink link =
        associate_anchor(anchor, graph, config_.accept_similarity, config_.reject_similarity, verifier);
    if (link.node) recalled.push_back(GroundedNode{*link.node, std::nullopt, "", false, true});
  }
  return recalled;
}

std::optional<mapping::ObjectId> StegnavAgent::rerank_same_class(const Query& query, mapping::ObjectId chosen) const {
  // image queries only: the text of a description query has no encoder here
  if (query.modality != QueryModality::image || !config_.ablation.qig || reference_feature_.empty()) return chosen;
  const mapping::SceneGraph& graph = world_->scene_graph();
  const mapping::ObjectNode* node = graph.find(chosen);
  if (node == nullptr) return chosen;
  const double chosen_similarity = perception::cosine_similarity(reference_feature_, node->feature);
  mapping::ObjectId best = chosen;
  double best_similarity = chosen_similarity;
  for (const GroundedNode& g : last_grounded_) {
    const mapping::ObjectNode* other = graph.find(g.id);
    if (other == nullptr || other->category != node->category || g.id == chosen) continue;
    const double s = perception::cosine_similarity(reference_feature_, other->feature);
    if (s >= chosen_similarity + config_.rerank_min_gain && s > best_similarity) best = g.id, best_similarity = s;
  }
  return best;
}

void StegnavAgent::store_anchor(const Query& query, mapping::ObjectId id) {
  const mapping::ObjectNode* node = world_->scene_graph().find(id);
  if (node == nullptr) return;
  EventAnchor anchor;
  anchor.node = id;
  anchor.category = query.category;
  anchor.modality = query.modality;
  anchor.question = query.question();
  anchor.reference_image = query.reference_image;
  anchor.terminal_feature = node->feature;
  anchor.terminal_crop = node->best_crop;
  anchor.room = node->room;
  long_term_.add(std::move(anchor));
}

bool StegnavAgent::verify_stop(const Query& query, DecisionRecord* record) {
  // the views of at most the latest verify_last_steps look-arounds: those
  // that show the target category first, newest first, then the latest
  const auto& steps = world_->recent_steps();
  std::vector<PromptListItem> items;
  std::vector<std::pair<const StepViews*, size_t>> chosen;
  const size_t first = steps.size() > static_cast<size_t>(config_.verify_last_steps)
                           ? steps.size() - static_cast<size_t>(config_.verify_last_steps)
                           : 0;
  for (size_t s = steps.size(); s-- > first;) {
    for (size_t v = 0; v < steps[s].views.size(); ++v) {
      for (const Detection& d : steps[s].views[v].detections) {
        if (d.category == query.category) {
          chosen.emplace_back(&steps[s], v);
          break;
        }
      }
    }
  }
  if (!steps.empty()) chosen.emplace_back(&steps.back(), 0);
  std::vector<std::pair<const StepViews*, size_t>> unique;
  for (const auto& c : chosen) {
    if (std::find(unique.begin(), unique.end(), c) == unique.end()) unique.push_back(c);
    if (static_cast<int>(unique.size()) >= config_.verify_max_images) break;
  }
  bool detector_sees_close = false;
  for (size_t k = 0; k < unique.size(); ++k) {
    const View& view = unique[k].first->views[unique[k].second];
    std::ostringstream caption;
    caption << "Observation " << k + 1 << " (step " << unique[k].first->step << ", view " << unique[k].second
            << "): detector sees ";
    if (view.detections.empty()) caption << "nothing";
    for (size_t i = 0; i < view.detections.size() && i < 6; ++i) {
      const Detection& d = view.detections[i];
      const std::optional<float> depth = median_depth_m(view, d);
      caption << (i ? ", " : "") << d.category << " " << fixed2(d.confidence);
      if (depth) caption << " at " << fixed2(*depth) << " m";
      if (d.category == query.category && depth && *depth <= 1.5f) detector_sees_close = true;
    }
    items.push_back(PromptListItem{caption.str(), view.rgb});
  }
  PromptFields fields;
  fields.text["QUESTION"] = query.question();
  if (query.modality == QueryModality::image) fields.images["REFERENCE_IMAGE"] = query.reference_image;
  fields.lists["TERMINAL_OBSERVATIONS"] = items;
  const vlm::VlmRequest request = prompts_.verification.fill(fields);
  const auto asked = client_->ask(request, [](std::string_view reply) { return vlm::parse_yes_no(reply); },
                                  [&] { return detector_sees_close; });
  trace_call(record, request, asked.replies, asked.value ? "Yes" : "No", asked.fell_back);
  return asked.value;
}

double distance_to_node_m(const Vec3f& p, const mapping::ObjectNode& node) { return distance_to_box_xz(p, node.box); }

}  // namespace stegnav::agent
