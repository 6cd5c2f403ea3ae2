// The loop of the STEGNav policy (paper Algorithms 1 and 2).
#include "stegnav/agent/stegnav_agent.hpp"
#include <nlohmann/json.hpp>

#include "stegnav/agent/view_geometry.hpp"

#include <algorithm>

#include "stegnav/core/error.hpp"

namespace stegnav::agent {

StegnavAgent::StegnavAgent(StegnavConfig config, RoomPriors priors, vlm::VlmClient* client)
    : config_(std::move(config)), priors_(std::move(priors)), client_(client),
      prompts_(PromptSet::load(config_.prompts_dir)), short_term_(config_.short_term_window),
      long_term_(config_.long_term_window) {
  STEGNAV_CHECK(client_ != nullptr, "StegnavAgent needs a VLM client");
}

void StegnavAgent::begin_episode(const EpisodeContext& context) {
  episode_ = context;
  world_ = std::make_unique<WorldModel>(config_, priors_);
  follower_ = std::make_unique<GoalFollower>(config_, world_.get());
  short_term_.clear();
  long_term_.clear();
  episode_step_ = 0;
  last_grounded_.clear();
}

void StegnavAgent::look_around(Embodiment& body) {
  const Observation obs = body.look_around(config_.views_per_step, config_.view_spacing_deg);
  world_->integrate_look_around(obs, episode_step_++);
  pose_ = obs.pose;
  last_pose_ = pose_;
  world_->refresh(pose_);
}

SubtaskOutcome StegnavAgent::run_subtask(const Query& query, Embodiment& body) {
  STEGNAV_CHECK(world_ != nullptr, "run_subtask before begin_episode");
  SubtaskOutcome outcome;
  short_term_.clear();
  reference_feature_.clear();
  if (!query.reference_image.empty()) {
    // the target's own pixels when the detector found its category in the
    // goal image (the whole image is mostly background), else the whole image
    const Detection* target = nullptr;
    for (const Detection& d : query.reference_detections) {
      if (d.category == query.category && (target == nullptr || d.confidence > target->confidence)) target = &d;
    }
    reference_feature_ =
        target != nullptr
            ? perception::compute_appearance(query.reference_image, target->box, &target->mask,
                                             config_.scene_graph.appearance)
            : perception::compute_appearance(query.reference_image, config_.scene_graph.appearance);
  }
  const int budget = step_budget(config_, episode_.scene_area_m2);
  int step = 0;
  while (step < budget && body.actions_left() > 1) {
    look_around(body);
    ++step;
    DecisionRecord record;
    record.step = step;
    record.prompts = nlohmann::json::array();
    // spatial axis: QIG, then (in compose) OFG; temporal axis: the anchors
    std::vector<GroundedNode> grounded = ground_instances(query, &record);
    for (const mapping::ObjectNode& node : world_->scene_graph().nodes()) {
      if (node.category == query.category) outcome.target_seen = true;
    }
    last_grounded_ = grounded;
    ComposedStep composed = compose(query, grounded, step);
    composed.graph.agent.budget = budget;
    const vlm::NavigationChoice choice = decide(query, composed, &record);
    bool ended = false;
    if (choice.id < 0) {
      // nothing to choose from: turn and step to see more
      record.goal = "explore";
      record.goal_kind = "explore";
      for (int i = 0; i < 3 && body.actions_left() > 1; ++i) body.execute(Action::turn_left), ++record.actions;
      if (body.actions_left() > 1) body.execute(Action::move_forward), ++record.actions;
      record.outcome = "explored";
    } else if (choice.target == vlm::NavigationChoice::Target::object) {
      const mapping::ObjectId node = composed.object_of_label.at(choice.id);
      for (const GroundedNode& g : grounded) {
        if (g.id == node && g.recalled) outcome.recalled_from_memory = true;
      }
      ended = pursue_object(query, node, &step, budget, body, &outcome, &record);
    } else if (choice.target == vlm::NavigationChoice::Target::frontier) {
      explore(*composed.frontier_of_label.at(choice.id), body, &record);
    } else {
      const auto [step_index, view_index] = composed.view_of_image.at(choice.id);
      const View& view = world_->recent_steps()[static_cast<size_t>(step_index)].views[static_cast<size_t>(view_index)];
      const std::optional<Vec3f> point = detection_point(view, choice.category);
      record.goal = cat("Image ", choice.id, ", ", choice.category);
      record.goal_kind = "image";
      if (point) {
        ended = pursue_point(query, *point, choice.category, &step, budget, body, &outcome, &record);
      } else {
        record.outcome = "no_detection";
      }
    }
    outcome.decisions.push_back(std::move(record));
    if (ended) {
      outcome.called_stop = true;
      outcome.stop_reason = "verified";
      break;
    }
  }
  if (!outcome.called_stop) outcome.stop_reason = step >= budget ? "budget" : "actions";
  outcome.high_level_steps = step;
  short_term_.clear();  // the short-term window lives for one subtask
  return outcome;
}

void StegnavAgent::trace_call(DecisionRecord* record, const vlm::VlmRequest& request,
                              const std::vector<vlm::VlmReply>& replies, const std::string& parsed,
                              bool fell_back) const {
  nlohmann::json call;
  call["kind"] = std::string(vlm::to_string(request.kind));
  std::string text;
  int images = 0;
  nlohmann::json image_files = nlohmann::json::array();
  for (const vlm::Message& message : request.messages) {
    for (const vlm::ContentPart& part : message.parts) {
      if (part.type == vlm::ContentPart::Type::text) {
        text += part.text + "\n";
      } else {
        ++images;
        text += "[image " + std::to_string(images) + "]\n";
        if (image_sink_) image_files.push_back(image_sink_(part.image));
      }
    }
  }
  call["prompt"] = text;
  call["images"] = images;
  if (image_sink_) call["image_files"] = image_files;
  nlohmann::json reply_texts = nlohmann::json::array();
  for (const vlm::VlmReply& reply : replies) reply_texts.push_back(reply.text);
  call["replies"] = reply_texts;
  call["parsed"] = parsed;
  call["fell_back"] = fell_back;
  record->prompts.push_back(std::move(call));
}

}  // namespace stegnav::agent
