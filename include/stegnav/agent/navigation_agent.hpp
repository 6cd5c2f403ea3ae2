#pragma once
// What the evaluation drives: an agent runs the subtasks of an episode in
// order on an Embodiment and says what it did. Agents keep their maps and
// long-term memory across the subtasks of one episode (lifelong
// navigation) and forget them at begin_episode().
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stegnav/agent/embodiment.hpp"
#include "stegnav/core/query.hpp"

namespace stegnav::agent {

struct EpisodeContext {
  std::uint64_t seed = 0;        // run seed mixed with the episode (reproducible noise, tie-breaks)
  double scene_area_m2 = 0.0;    // horizontal area of the scene's bounding box (the budget B)
  std::string episode_label;     // "scene/episode" for traces and logs
};

// One high-level decision, as a trace records it (and the report shows it).
struct DecisionRecord {
  int step = 0;                  // high-level step within the subtask
  std::string goal;              // "Object 12", "Frontier 3", "Image 4, chair", or "explore" (fallback)
  std::string goal_kind;         // object, frontier, image
  bool goal_has_position = false;
  Vec3f goal_position_m = Vec3f::Zero();  // where the agent headed (node centre, frontier, image point)
  Box3f goal_box;                // the chosen node's box (object goals), for the eval's identity check
  std::string goal_category;     // the chosen node's category
  std::string outcome;           // reached, blocked, verified, rejected, unreachable, budget
  double travelled_m = 0.0;
  int actions = 0;
  std::vector<Vec3f> path;       // positions walked (feet), one per forward step
  nlohmann::json prompts;        // the VLM calls of this step: kind, prompt text, images, reply, parsed
};

struct SubtaskOutcome {
  bool called_stop = false;  // the agent issued subtask_stop
  int high_level_steps = 0;
  std::vector<DecisionRecord> decisions;
  bool recalled_from_memory = false;  // a long-term anchor supplied the chosen node
  bool target_seen = false;           // a node of the target category existed at some decision
  std::string stop_reason;            // verified, budget, actions, no_goal
};

class NavigationAgent {
 public:
  virtual ~NavigationAgent() = default;
  virtual std::string name() const = 0;
  virtual void begin_episode(const EpisodeContext& context) = 0;
  // Runs one subtask until the agent calls subtask_stop or runs out of its
  // budget (high-level steps or the embodiment's actions).
  virtual SubtaskOutcome run_subtask(const Query& query, Embodiment& body) = 0;
  // The agent's own bird's-eye map now (occupancy, frontiers, scene-graph
  // nodes, the given trajectory), or an empty image when it keeps none.
  virtual RgbImage map_picture(const std::vector<Vec3f>& trajectory_m, const std::optional<Vec3f>& target_m) const {
    (void)trajectory_m;
    (void)target_m;
    return RgbImage();
  }
};

using NavigationAgentPtr = std::unique_ptr<NavigationAgent>;

// Where a trace's prompt images go: returns the name the trace records for
// the image (the evaluation writes it to a file); unset = images not kept.
using TraceImageSink = std::function<std::string(const RgbImage& image)>;

}  // namespace stegnav::agent
