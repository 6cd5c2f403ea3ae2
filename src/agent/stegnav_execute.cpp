// The navigation decision (prompt 3) and its execution: object goals with
// commitment over several motion segments and stop verification, frontier
// goals reconsidered after the next map update, image goals.
#include <algorithm>
#include <cmath>
#include <limits>

#include "stegnav/agent/stegnav_agent.hpp"

namespace stegnav::agent {
namespace {


}  // namespace

vlm::NavigationChoice StegnavAgent::decide(const Query& query, const ComposedStep& composed, DecisionRecord* record) {
  vlm::NavigationIds ids;
  for (const auto& [label, id] : composed.object_of_label) ids.objects.insert(label);
  for (const auto& [label, frontier] : composed.frontier_of_label) ids.frontiers.insert(label);
  for (const auto& [label, view] : composed.view_of_image) ids.images.insert(label);
  PromptFields fields;
  fields.text["B"] = std::to_string(composed.graph.agent.budget);
  fields.text["QUESTION"] = query.question();
  fields.text["SERIALIZED_EVENT_GRAPH"] = serialize(composed.graph);
  fields.lists["ORDERED_IMAGE_LIST"] = image_list(composed.graph);
  if (query.modality == QueryModality::image) fields.images["REFERENCE_IMAGE"] = query.reference_image;
  const vlm::VlmRequest request = prompts_.navigation.fill(fields);
  // fallback: the most relevant reachable target object, else the reachable
  // frontier with the best gain per metre, else nothing (id -1)
  auto fallback = [&] {
    vlm::NavigationChoice choice;
    double best = -1.0;
    for (const ObjectRow& o : composed.graph.objects) {
      if (o.category != query.category || (o.navigation && !o.reachable)) continue;
      const double score = o.relevance.value_or(0.5);
      if (score > best) best = score, choice = vlm::NavigationChoice{vlm::NavigationChoice::Target::object, o.id, ""};
    }
    if (best >= 0.0) return choice;
    for (const auto& [label, frontier] : composed.frontier_of_label) {
      if (!frontier->reachable) continue;
      const double score = frontier->gain_m2 / (1.0 + frontier->path_cost_m);
      if (score > best) best = score, choice = vlm::NavigationChoice{vlm::NavigationChoice::Target::frontier, label, ""};
    }
    if (best < 0.0) choice.id = -1;
    return choice;
  };
  if (ids.objects.empty() && ids.frontiers.empty() && ids.images.empty()) return fallback();
  const auto asked = client_->ask(
      request, [&](std::string_view reply) { return vlm::parse_navigation_choice(reply, ids); }, fallback);
  const vlm::NavigationChoice& c = asked.value;
  std::string parsed = c.id < 0 ? "none"
                       : c.target == vlm::NavigationChoice::Target::object   ? cat("Object ", c.id)
                       : c.target == vlm::NavigationChoice::Target::frontier ? cat("Frontier ", c.id)
                                                                              : cat("Image ", c.id, ", ", c.category);
  trace_call(record, request, asked.replies, parsed, asked.fell_back);
  return c;
}

void StegnavAgent::explore(const mapping::Frontier& frontier, Embodiment& body, DecisionRecord* record) {
  record->goal = cat("Frontier ", frontier.id.value);
  record->goal_kind = "frontier";
  record->goal_has_position = true;
  record->goal_position_m = Vec3f(frontier.center_xz_m.x(), pose_.position_m.y(), frontier.center_xz_m.y());
  ShortTermEvent event;
  event.target = ShortTermEvent::Target::frontier;
  event.target_id = frontier.id.value;
  event.goal_xz = frontier.center_xz_m;
  event.from_xz = xz(pose_.position_m);
  WalkRequest request;
  request.goal_xz = frontier.reachable ? frontier.approach_xz_m : frontier.center_xz_m;
  request.arrive_distance_m = 0.3;
  request.horizon_m = config_.frontier_horizon_m;
  request.projection_max_m = config_.goal_projection_max_m;
  const WalkResult walked = follower_->walk(request, body, pose_);
  pose_ = walked.pose;
  event.to_xz = xz(pose_.position_m);
  event.travelled_m = walked.travelled_m;
  for (const Vec3f& p : walked.path) {
    event.trajectory_xz.push_back(xz(p));
    const std::string room = world_->room_label_at(p);
    if (event.regions.empty() || event.regions.back() != room) event.regions.push_back(room);
  }
  event.outcome = walked.status == WalkResult::Status::arrived ? "reached" : to_string(walked.status);
  record->outcome = event.outcome;
  record->travelled_m += walked.travelled_m;
  record->actions += walked.actions;
  record->path.insert(record->path.end(), walked.path.begin(), walked.path.end());
  short_term_.append(std::move(event));
}

bool StegnavAgent::pursue_object(const Query& query, mapping::ObjectId chosen, int* step, int budget,
                                 Embodiment& body, SubtaskOutcome* outcome, DecisionRecord* record) {
  (void)outcome;
  const mapping::ObjectId node_id = rerank_same_class(query, chosen).value_or(chosen);
  mapping::ObjectId live_id = node_id;
  record->goal = cat("Object ", mapping::to_int(node_id));
  record->goal_kind = "object";
  ShortTermEvent event;
  event.target = ShortTermEvent::Target::object;
  event.target_id = static_cast<int>(mapping::to_int(node_id));
  event.from_xz = xz(pose_.position_m);
  bool ended = false;
  for (int segment = 0; segment < config_.object_commit_segments; ++segment) {
    const mapping::SceneGraph& graph = world_->scene_graph();
    const mapping::ObjectNode* node = graph.find(live_id);
    if (node == nullptr) {
      if (const auto merged = graph.merged_into(live_id)) node = graph.find(*merged), live_id = *merged;
    }
    if (node == nullptr) {
      event.outcome = "lost";
      break;
    }
    event.category = node->category;
    event.goal_xz = xz(node->center());
    record->goal_has_position = true;
    record->goal_position_m = node->center();
    record->goal_box = node->box;
    record->goal_category = node->category;
    WalkRequest request;
    request.goal_xz = xz(node->center());
    request.arrive_distance_m = config_.arrive_distance_m;
    request.horizon_m = config_.object_horizon_m;
    request.projection_max_m = config_.goal_projection_max_m;
    const WalkResult walked = follower_->walk(request, body, pose_);
    pose_ = walked.pose;
    event.travelled_m += walked.travelled_m;
    record->travelled_m += walked.travelled_m;
    record->actions += walked.actions;
    record->path.insert(record->path.end(), walked.path.begin(), walked.path.end());
    for (const Vec3f& p : walked.path) {
      event.trajectory_xz.push_back(xz(p));
      const std::string room = world_->room_label_at(p);
      if (event.regions.empty() || event.regions.back() != room) event.regions.push_back(room);
    }
    if (walked.status == WalkResult::Status::arrived) {
      int actions = 0;
      pose_ = follower_->face(xz(node->center()), body, pose_, &actions);
      record->actions += actions;
      // the terminal observation: a look-around, then the verifier
      if (body.actions_left() <= 1) {
        event.outcome = "out_of_actions";
        break;
      }
      look_around(body);
      const bool verified = verify_stop(query, record);
      if (verified) {
        // w_k: the terminal observation's instance is the selected node and
        // the body is within delta of it
        const mapping::SceneGraph& now = world_->scene_graph();
        const mapping::ObjectNode* selected = now.find(live_id);
        const mapping::ObjectNode* terminal = nullptr;
        double terminal_distance = std::numeric_limits<double>::infinity();
        for (const mapping::ObjectNode& n : now.nodes()) {
          if (n.category != query.category) continue;
          const double d = distance_to_node_m(pose_.position_m, n);
          if (d < terminal_distance) terminal_distance = d, terminal = &n;
        }
        // same-class nodes within the association radius are one instance
        const bool same_instance =
            terminal == selected ||
            (terminal != nullptr && selected != nullptr &&
             (terminal->center() - selected->center()).norm() <= config_.association_radius_m);
        const bool anchor = selected != nullptr && same_instance &&
                            distance_to_node_m(pose_.position_m, *selected) <= config_.verify_distance_m;
        if (anchor && config_.ablation.dwm) store_anchor(query, live_id);
        body.execute(Action::subtask_stop);
        ++record->actions;
        event.outcome = "verified";
        ended = true;
      } else {
        event.outcome = "rejected";
      }
      break;
    }
    if (walked.status != WalkResult::Status::horizon) {
      event.outcome = to_string(walked.status);
      break;
    }
    // the commitment continues after the next map update
    if (*step >= budget || body.actions_left() <= 1) {
      event.outcome = "budget";
      break;
    }
    look_around(body);
    ++*step;
    event.outcome = "committed";
  }
  event.to_xz = xz(pose_.position_m);
  record->outcome = event.outcome;
  short_term_.append(std::move(event));
  return ended;
}

bool StegnavAgent::pursue_point(const Query& query, const Vec3f& point, const std::string& category, int* step,
                                int budget, Embodiment& body, SubtaskOutcome* outcome, DecisionRecord* record) {
  (void)outcome;
  record->goal_has_position = true;
  record->goal_position_m = point;
  record->goal_category = category;
  ShortTermEvent event;
  event.target = ShortTermEvent::Target::image;
  event.category = category;
  event.goal_xz = xz(point);
  event.from_xz = xz(pose_.position_m);
  bool ended = false;
  for (int segment = 0; segment < config_.object_commit_segments; ++segment) {
    WalkRequest request;
    request.goal_xz = xz(point);
    request.arrive_distance_m = config_.arrive_distance_m;
    request.horizon_m = config_.object_horizon_m;
    request.projection_max_m = config_.goal_projection_max_m;
    const WalkResult walked = follower_->walk(request, body, pose_);
    pose_ = walked.pose;
    event.travelled_m += walked.travelled_m;
    record->travelled_m += walked.travelled_m;
    record->actions += walked.actions;
    record->path.insert(record->path.end(), walked.path.begin(), walked.path.end());
    for (const Vec3f& p : walked.path) event.trajectory_xz.push_back(xz(p));
    if (walked.status == WalkResult::Status::arrived) {
      int actions = 0;
      pose_ = follower_->face(xz(point), body, pose_, &actions);
      record->actions += actions;
      if (body.actions_left() <= 1) {
        event.outcome = "out_of_actions";
        break;
      }
      look_around(body);
      if (verify_stop(query, record)) {
        body.execute(Action::subtask_stop);
        ++record->actions;
        event.outcome = "verified";
        ended = true;
      } else {
        event.outcome = "rejected";
      }
      break;
    }
    if (walked.status != WalkResult::Status::horizon || *step >= budget || body.actions_left() <= 1) {
      event.outcome = to_string(walked.status);
      break;
    }
    look_around(body);
    ++*step;
    event.outcome = "committed";
  }
  event.to_xz = xz(pose_.position_m);
  record->outcome = event.outcome;
  short_term_.append(std::move(event));
  return ended;
}

}  // namespace stegnav::agent
