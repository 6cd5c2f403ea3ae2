#pragma once
// The STEGNav policy (paper Algorithms 1 and 2): each high-level step
// observes seven RGB-D views, updates the maps, grounds the query onto
// instances (QIG), grounds frontiers on the occupancy map (OFG), links the
// dual-window memory (DWM), composes and serialises the event graph, asks
// the VLM for a goal and executes it; after reaching an object goal it
// verifies the stop with the VLM. The ablation switches turn the
// components off one by one.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stegnav/agent/agent_config.hpp"
#include "stegnav/agent/dual_window_memory.hpp"
#include "stegnav/agent/event_graph.hpp"
#include "stegnav/agent/goal_follower.hpp"
#include "stegnav/agent/navigation_agent.hpp"
#include "stegnav/agent/prompt_template.hpp"
#include "stegnav/agent/world_model.hpp"
#include "stegnav/core/room_priors.hpp"
#include "stegnav/vlm/client.hpp"

namespace stegnav::agent {

// The grounded instances of one step (QIG output).
struct GroundedNode {
  mapping::ObjectId id{};
  std::optional<double> relevance;  // grounding (or appearance fallback) relevance
  std::string description;          // grounding description
  bool query_edge = false;          // among the top query_edges instances
  bool recalled = false;            // supplied by a long-term anchor
};

// One composed step: the event graph and how its prompt labels map back.
struct ComposedStep {
  EventGraph graph;
  std::map<int, mapping::ObjectId> object_of_label;
  std::map<int, const mapping::Frontier*> frontier_of_label;
  std::map<int, std::pair<int, int>> view_of_image;  // image label -> (recent step index, view index)
};

// Floor-plane distance (in metres) from a point to a node's box (0 inside).
double distance_to_node_m(const Vec3f& p, const mapping::ObjectNode& node);

class StegnavAgent : public NavigationAgent {
 public:
  // `client` is this worker's VLM client (not shared across threads).
  StegnavAgent(StegnavConfig config, RoomPriors priors, vlm::VlmClient* client);

  std::string name() const override { return "stegnav"; }
  void begin_episode(const EpisodeContext& context) override;
  SubtaskOutcome run_subtask(const Query& query, Embodiment& body) override;
  RgbImage map_picture(const std::vector<Vec3f>& trajectory_m, const std::optional<Vec3f>& target_m) const override {
    return world_ ? world_->picture(trajectory_m, target_m, last_pose_) : RgbImage();
  }

  const StegnavConfig& config() const { return config_; }
  // Keeps every prompt image through `sink` and records its name in the trace.
  void set_trace_image_sink(TraceImageSink sink) { image_sink_ = std::move(sink); }
  const PromptSet& prompts() const { return prompts_; }
  const WorldModel* world() const { return world_.get(); }

 private:
  // the stages of one high-level step (stegnav_*.cpp)
  std::vector<GroundedNode> ground_instances(const Query& query, DecisionRecord* record);
  std::vector<mapping::ObjectId> prefilter(const Query& query, DecisionRecord* record);
  std::vector<GroundedNode> link_long_term(const Query& query, DecisionRecord* record);
  ComposedStep compose(const Query& query, const std::vector<GroundedNode>& grounded, int step) const;
  vlm::NavigationChoice decide(const Query& query, const ComposedStep& composed, DecisionRecord* record);
  bool verify_stop(const Query& query, DecisionRecord* record);
  std::optional<mapping::ObjectId> rerank_same_class(const Query& query, mapping::ObjectId chosen) const;

  // execution of a chosen goal; returns true when the subtask ended (stop)
  bool pursue_object(const Query& query, mapping::ObjectId node, int* step, int budget, Embodiment& body,
                     SubtaskOutcome* outcome, DecisionRecord* record);
  bool pursue_point(const Query& query, const Vec3f& point, const std::string& category, int* step, int budget,
                    Embodiment& body, SubtaskOutcome* outcome, DecisionRecord* record);
  void explore(const mapping::Frontier& frontier, Embodiment& body, DecisionRecord* record);
  void look_around(Embodiment& body);
  void store_anchor(const Query& query, mapping::ObjectId node);

  // VLM call bookkeeping for traces
  void trace_call(DecisionRecord* record, const vlm::VlmRequest& request, const std::vector<vlm::VlmReply>& replies,
                  const std::string& parsed, bool fell_back) const;

  StegnavConfig config_;
  RoomPriors priors_;
  vlm::VlmClient* client_;
  PromptSet prompts_;
  EpisodeContext episode_;
  std::unique_ptr<WorldModel> world_;
  std::unique_ptr<GoalFollower> follower_;
  ShortTermWindow short_term_;
  LongTermWindow long_term_;
  BodyPose pose_;
  int episode_step_ = 0;
  BodyPose last_pose_;
  perception::AppearanceFeature reference_feature_;
  std::vector<GroundedNode> last_grounded_;
  TraceImageSink image_sink_;
};

}  // namespace stegnav::agent
