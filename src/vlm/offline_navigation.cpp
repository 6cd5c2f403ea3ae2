// Prompt 3, navigation over the serialised event graph: a target object when
// one qualifies, else an earlier image that shows the target, else the best
// frontier.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "offline_graph.hpp"
#include "offline_image.hpp"
#include "offline_rules.hpp"
#include "reply_text.hpp"

namespace stegnav::vlm::offline {
namespace {


// What the navigation rules know of the query.
struct NavigationGoal {
  std::string target;
  Modality modality = Modality::object;
  DescriptionFacts facts;
  const RgbImage* reference = nullptr;
  std::optional<Feature> reference_feature;
  std::optional<ReferenceWindows> reference_windows;  // for object crops
};

NavigationGoal read_goal(const PromptText& prompt, const EventGraph& graph, const Context& context) {
  NavigationGoal goal;
  std::string question;
  for (size_t i = 0; i < prompt.lines.size(); ++i) {
    if (const auto q = after(prompt.lines[i], "Question:")) {
      question = *q;
      goal.reference = prompt.image_after(i);
      break;
    }
  }
  std::set<std::string> categories = context.categories();
  for (const GraphObject& o : graph.objects) categories.insert(o.category);
  const QuestionFacts facts = read_question(question, categories);
  goal.target = graph.target.empty() ? facts.category : graph.target;
  goal.modality = facts.modality;
  if (graph.modality == "object") goal.modality = Modality::object;
  if (graph.modality == "image") goal.modality = Modality::image;
  if (graph.modality == "description" || graph.modality == "language") goal.modality = Modality::description;
  goal.facts = read_description(facts.description, context.priors.colour_names(), goal.target);
  if (goal.reference != nullptr) {
    goal.reference_feature = appearance(*goal.reference);
    goal.reference_windows = reference_windows(*goal.reference);
  }
  return goal;
}

std::string modality_name(Modality m) {
  switch (m) {
    case Modality::object: return "object";
    case Modality::description: return "description";
    case Modality::image: return "image";
  }
  return "object";
}

// The relevance of a target-category object before the category factor, and how it was judged.
double object_relevance(const GraphObject& o, const EventGraph& graph, const NavigationGoal& goal, const Context& context,
                        std::string* how) {
  const OfflineNavigationWeights& w = context.config.navigation;
  if (goal.modality == Modality::object) {
    *how = "category match";
    return 1.0;
  }
  if (o.relevance) {
    *how = cat("relevance ", fixed2(*o.relevance));
    return *o.relevance;
  }
  const Evidence* evidence = o.image ? graph.evidence_at(*o.image) : nullptr;
  const RgbImage* view = evidence != nullptr ? evidence->image : nullptr;
  if (goal.modality == Modality::image && goal.reference_windows && view != nullptr) {
    // the object's crop against the part of the reference that shows it
    const double sim = located_similarity(*goal.reference_windows, *view);
    const OfflineGroundingWeights& g = context.config.grounding;
    *how = cat("image similarity ", fixed2(sim));
    return sigmoid(g.sharpness * (sim - g.midpoint));
  }
  if (goal.modality == Modality::description && !goal.facts.empty()) {
    InstanceEvidence instance{o.category, o.room, {}, view};
    for (const GraphRelation& r : graph.relations) {
      if (r.a.first == o.id) instance.near.push_back(r.b.second);
      if (r.b.first == o.id) instance.near.push_back(r.a.second);
    }
    std::string words;
    const double m = description_match(goal.facts, goal.target, instance, context, &words);
    *how = words;
    return m;
  }
  *how = "no instance evidence";
  return w.unknown_relevance;
}

// Outcomes (lower case) of an object event that got to the object, or
// failed to, without a verified stop.
bool ended_without_success(const std::string& outcome) {
  return outcome == "rejected" || outcome == "blocked" || outcome == "unreachable" || outcome == "lost";
}

struct Pick {
  std::string first_line;
  std::string reason;
  double score = -std::numeric_limits<double>::infinity();
};

// qualify: only objects at or above the relevance threshold; any_reachability:
// also objects the graph marks unreachable (the last resort)
std::optional<Pick> pick_object(const EventGraph& graph, const NavigationGoal& goal, const Context& context, bool qualify,
                                bool any_reachability = false) {
  const OfflineNavigationWeights& w = context.config.navigation;
  // events that ended at each object without success (verification
  // rejected it, or it could not be reached): the penalty grows with their
  // number, so with nothing left to explore the choice moves on to the next
  // candidate instead of re-picking the one verification just rejected. An
  // event still on its way there (committed, or cut short by the budget) is
  // progress, not a visit.
  std::map<int, int> visits;
  for (const GraphEvent& e : graph.events) {
    if (e.target == "object" && ended_without_success(e.outcome)) ++visits[e.target_id];
  }
  std::set<int> anchored;
  for (const GraphAnchor& a : graph.anchors) {
    const bool compatible = goal.modality == Modality::object || a.modality == modality_name(goal.modality);
    if (a.category == goal.target && a.node && compatible) anchored.insert(*a.node);
  }
  std::optional<Pick> best;
  for (const GraphObject& o : graph.objects) {
    const double match = context.match(goal.target, o.category, w.look_alike_factor);
    if (match <= 0.0 || (!any_reachability && o.reachable == std::optional<bool>(false))) continue;
    std::string how;
    double relevance = match * object_relevance(o, graph, goal, context, &how);
    const auto visited = visits.find(o.id);
    const int times = visited == visits.end() ? 0 : visited->second;
    relevance -= w.revisit_penalty * times;
    const bool anchor = anchored.count(o.id) > 0;
    if (anchor) relevance += w.anchor_bonus;
    if (qualify && relevance < w.relevance_threshold) continue;
    const double cost = o.path_cost_m.value_or(0.0);
    const double score = relevance - w.object_cost_per_m * cost + context.jitter(cat("object ", o.id));
    if (best && score <= best->score) continue;
    std::string reason = cat(o.category, " object ", o.id, ": ", how);
    if (o.path_cost_m) reason += cat(", path ", fixed2(*o.path_cost_m), " m");
    if (anchor) reason += ", as a historical anchor";
    if (times == 1) reason += ", visited before";
    if (times > 1) reason += cat(", visited ", times, " times before");
    best = Pick{cat("Object ", o.id), reason, score};
  }
  return best;
}

// An earlier view that shows the target when no object node of its category exists.
std::optional<Pick> pick_image(const EventGraph& graph, const NavigationGoal& goal, const Context& context) {
  const bool represented = std::any_of(graph.objects.begin(), graph.objects.end(),
                                       [&](const GraphObject& o) { return o.category == goal.target; });
  if (represented || goal.target.empty()) return std::nullopt;
  std::optional<Pick> best;
  for (const Evidence& e : graph.evidence) {
    if (e.caption.rfind("step", 0) != 0) continue;
    double score = 0.0;
    std::string reason;
    if (e.caption.find(goal.target) != std::string::npos) {
      score = 1.0;
      reason = cat("image ", e.index, " is captioned with the ", goal.target);
    } else if (goal.modality == Modality::image && goal.reference_feature && e.image != nullptr) {
      score = similarity(*goal.reference_feature, appearance(*e.image));
      if (score < context.config.navigation.image_threshold) continue;
      reason = cat("image ", e.index, " resembles the reference (similarity ", fixed2(score), ")");
    } else {
      continue;
    }
    if (!best || score > best->score) best = Pick{cat("Image ", e.index, ", ", goal.target), reason, score};
  }
  return best;
}

std::optional<Pick> pick_frontier(const EventGraph& graph, const NavigationGoal& goal, const Context& context) {
  const OfflineNavigationWeights& w = context.config.navigation;
  std::set<int> recent;
  for (const GraphEvent& e : graph.events) {
    if (e.target == "frontier" &&
        (e.outcome.find("reached") != std::string::npos || e.outcome.find("explored") != std::string::npos)) {
      recent.insert(e.target_id);
    }
  }
  // the frontier the latest decision was still heading for (its motion
  // horizon ended before it got there): carrying on avoids zig-zagging
  // between frontiers of similar score
  int heading_for = -1;
  if (!graph.events.empty() && graph.events.back().target == "frontier" &&
      graph.events.back().outcome.find("horizon") != std::string::npos) {
    heading_for = graph.events.back().target_id;
  }
  const bool any_reachable = std::any_of(graph.frontiers.begin(), graph.frontiers.end(),
                                         [](const GraphFrontier& f) { return f.reachable != false; });
  std::optional<Pick> best;
  for (const GraphFrontier& f : graph.frontiers) {
    if (any_reachable && f.reachable == std::optional<bool>(false)) continue;
    const double gain = f.gain_m2 ? *f.gain_m2 / (*f.gain_m2 + w.gain_half_m2) : 0.5;
    double link = 0.0;
    std::string linked;
    for (const IdCategory& a : f.anchors) {
      const double l = std::max(context.match(goal.target, a.second, 0.6),
                                context.priors.co_occurs(goal.target, a.second));
      if (l > link) {
        link = l;
        linked = a.second;
      }
    }
    double score = gain - w.frontier_cost_per_m * f.path_cost_m.value_or(0.0) + w.semantic * link;
    if (f.visited) score -= w.visited_penalty;
    if (recent.count(f.id) > 0) score -= w.recent_penalty;
    if (f.id == heading_for) score += w.continue_bonus;
    score += context.jitter(cat("frontier ", f.id));
    if (best && score <= best->score) continue;
    std::string reason = cat("explore frontier ", f.id);
    if (f.gain_m2) reason += cat(": gain ", fixed2(*f.gain_m2), " m2");
    if (f.path_cost_m) reason += cat(" at ", fixed2(*f.path_cost_m), " m");
    if (link > 0.0) reason += cat(", near ", linked);
    if (f.visited || recent.count(f.id) > 0) reason += ", visited before";
    if (f.id == heading_for) reason += ", on the way there";
    best = Pick{cat("Frontier ", f.id), reason, score};
  }
  return best;
}

}  // namespace

std::string answer_navigation(const PromptText& prompt, const Context& context) {
  const EventGraph graph = read_event_graph(prompt);
  const NavigationGoal goal = read_goal(prompt, graph, context);
  std::optional<Pick> pick = pick_object(graph, goal, context, true);
  if (!pick) pick = pick_image(graph, goal, context);
  if (!pick) pick = pick_frontier(graph, goal, context);
  // nothing to explore: the most plausible object, however weak
  if (!pick) pick = pick_object(graph, goal, context, false);
  // nothing reachable on the agent's map (it may be boxed in by its own
  // obstacles): an object all the same, the planner projects the goal
  if (!pick) pick = pick_object(graph, goal, context, false, true);
  if (!pick) return "No navigation goal is available in the event graph.";
  return cat(pick->first_line, "\n", pick->reason, "\n");
}

}  // namespace stegnav::vlm::offline
