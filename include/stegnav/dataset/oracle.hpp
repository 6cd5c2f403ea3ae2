#pragma once
// A scripted oracle: walks the geodesic shortest path with the agent's
// discrete actions and stops there, to check that episodes can be solved
// and that the metrics reward it (SR 1, SPL near 1). It sees the ground
// truth (view points, the nav grid): a reference, not an agent.
//
// It follows the smoothed shortest path to its target view point (the
// nearest one when the subtask starts), planned again when the path's next
// waypoint leaves straight reach. Each step it scores every
// heading reachable by turning (multiples of turn_deg from the current one)
// by the predicted remaining length after one forward step along it (steps
// that would collide are skipped), turns towards the best, or moves forward
// when already facing it. Where that finds no step that gets closer (past
// corners the prediction misjudges), the grid distance field of the target
// decides. It calls subtask_stop within stop_distance_m of
// the target, or when no step gets closer: within a step of it, or stuck
// before a passage too narrow for any of its headings. When stuck, run_oracle
// turns to the nearest view point more than 0.75 m from the one it could not
// reach (the rest of that pocket); the episode generators drop episodes it
// still cannot solve.
#include <optional>
#include <vector>

#include "stegnav/core/action.hpp"
#include "stegnav/dataset/goat_episode.hpp"
#include "stegnav/dataset/metrics.hpp"
#include "stegnav/dataset/objectnav_episode.hpp"
#include "stegnav/sim/agent_body.hpp"
#include "stegnav/sim/geodesic.hpp"

namespace stegnav::dataset {

class GeodesicFollower {
 public:
  // The planner (one per thread) must outlive the follower.
  GeodesicFollower(sim::GeodesicPlanner* planner, double stop_distance_m);
  // The next action towards `target_m`.
  Action next_action(const sim::AgentBody& body, const Vec3f& target_m);
  // After a subtask_stop: true when it stopped more than a step from the
  // target because no step got closer.
  bool stuck() const { return stuck_; }

 private:
  // The path from where the body stands: the last plan while its next
  // waypoint stays in straight reach, else planned again.
  const std::vector<Vec3f>& path_from(const sim::AgentBody& body, const Vec3f& target_m);
  // Turns (> 0 left, < 0 right) to the heading whose forward step scores
  // best, when that beats standing still; by the path, or by the grid field.
  std::optional<int> best_turns(const sim::AgentBody& body, bool by_field);

  sim::GeodesicPlanner& planner_;
  double stop_distance_m_;
  Vec3f path_start_ = Vec3f::Zero(), path_target_ = Vec3f::Zero();
  std::vector<Vec3f> path_;
  std::vector<double> rest_;  // rest_[i]: length of path_ from waypoint i on
  Vec3f field_target_ = Vec3f::Zero();
  std::vector<float> field_;  // grid distance of every node to field_target_
  bool stuck_ = false;
};

struct OracleConfig {
  sim::AgentBodyConfig body;     // step and turn amounts (GOAT-Bench: 0.25 m, 30 degrees)
  double stop_distance_m = 0.2;  // how close to the target view point it walks
  int max_steps = 500;           // actions a subtask, stop included
};

// Runs the oracle through an episode, subtask after subtask (each starts
// where the previous one stopped), and records what the metrics need.
std::vector<SubtaskRecord> run_oracle(const GoatFile& file, const GoatEpisode& episode, const sim::NavGrid& grid,
                                      const OracleConfig& config);
std::vector<SubtaskRecord> run_oracle(const ObjectNavFile& file, const ObjectNavEpisode& episode,
                                      const sim::NavGrid& grid, const OracleConfig& config);
// True when every record succeeds under the protocol.
bool all_succeed(const std::vector<SubtaskRecord>& records, const SuccessProtocol& protocol);

}  // namespace stegnav::dataset
