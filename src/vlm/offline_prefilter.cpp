// Prompt 1, the category prefilter: rank scene-graph nodes for the target.
#include <algorithm>
#include <map>

#include "offline_graph.hpp"
#include "offline_rules.hpp"
#include "reply_text.hpp"

namespace stegnav::vlm::offline {
namespace {

constexpr int kDefaultMaxSelected = 20;

// "... at most <N>." of the output-format line.
int max_selected(const PromptText& prompt) {
  for (const std::string& line : prompt.lines) {
    const std::string low = detail::lower(line);
    const size_t at = low.find("at most ");
    if (low.find("identifier") == std::string::npos || at == std::string::npos) continue;
    std::string rest;
    if (const auto n = leading_id(low.substr(at + 8), &rest)) return std::max(1, *n);
  }
  return kDefaultMaxSelected;
}

// The node lines after "Scene graph:".
std::vector<SceneNode> scene_nodes(const PromptText& prompt) {
  std::vector<SceneNode> nodes;
  bool inside = false;
  for (const std::string& line : prompt.lines) {
    if (line == "Scene graph:") {
      inside = true;
      continue;
    }
    if (!inside) continue;
    if (line.rfind("Output format", 0) == 0) break;
    if (auto node = read_scene_node(line)) nodes.push_back(std::move(*node));
  }
  return nodes;
}

bool adjacent(const SceneNode& a, const SceneNode& b) {
  const auto has = [](const SceneNode& n, int id) {
    return std::find(n.neighbours.begin(), n.neighbours.end(), id) != n.neighbours.end();
  };
  return has(a, b.id) || has(b, a.id);
}

}  // namespace

std::string answer_prefilter(const PromptText& prompt, const Context& context) {
  const std::vector<SceneNode> nodes = scene_nodes(prompt);
  if (nodes.empty()) return "No scene-graph object is given, so none can be selected.";
  std::set<std::string> categories = context.categories();
  for (const SceneNode& node : nodes) categories.insert(node.category);
  const std::string target = read_question(question_line(prompt), categories).category;
  const OfflinePrefilterWeights& w = context.config.prefilter;

  std::map<int, const SceneNode*> by_id;
  for (const SceneNode& node : nodes) by_id[node.id] = &node;
  // each node's own score: category link, room likelihood, a target neighbour
  std::vector<double> score(nodes.size());
  std::vector<bool> exact(nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i) {
    const SceneNode& n = nodes[i];
    exact[i] = n.category == target;
    double s = std::max(context.match(target, n.category, w.look_alike),
                        w.co_occurrence * context.priors.co_occurs(target, n.category));
    s += w.room * context.room_weight(n.room, target);
    const bool target_near = std::any_of(n.neighbours.begin(), n.neighbours.end(), [&](int id) {
      const auto it = by_id.find(id);
      return it != by_id.end() && it->second->category == target;
    });
    if (target_near) s += w.neighbour;
    score[i] = s + context.jitter(cat("node ", n.id));
  }
  // greedy selection; a node next to already selected ones loses
  // `diversity` per such neighbour (the target category never does)
  const size_t limit = static_cast<size_t>(max_selected(prompt));
  std::vector<bool> taken(nodes.size(), false);
  std::vector<size_t> selected;
  while (selected.size() < std::min(limit, nodes.size())) {
    size_t best = nodes.size();
    double best_value = 0.0;
    for (size_t i = 0; i < nodes.size(); ++i) {
      if (taken[i]) continue;
      double value = score[i] + (exact[i] ? 1.0 : 0.0);
      if (!exact[i]) {
        for (size_t s : selected) {
          if (adjacent(nodes[i], nodes[s])) value -= w.diversity;
        }
      }
      if (best == nodes.size() || value > best_value) {
        best = i;
        best_value = value;
      }
    }
    if (!selected.empty() && best_value < w.min_score) break;
    taken[best] = true;
    selected.push_back(best);
  }
  std::string reply;
  for (size_t i : selected) reply += cat(nodes[i].id, "\n");
  return reply;
}

}  // namespace stegnav::vlm::offline
