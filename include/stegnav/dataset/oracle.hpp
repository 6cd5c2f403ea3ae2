#pragma once
// A scripted oracle: walks the geodesic shortest path with the agent's
// discrete actions and stops there, to check that episodes can be solved
// and that the metrics reward it (SR 1, SPL near 1). It sees the ground
// truth (view points, the nav grid): a reference, not an agent.
//
// Each step it plans the smoothed shortest path from where it stands to its
// target view point (the nearest one when the subtask starts), scores every
// heading reachable by turning (multiples of turn_deg from the current one)
// by the predicted remaining length after one forward step along it (steps
// that would collide are skipped), turns towards the best, or moves forward
// when already facing it. It calls subtask_stop within stop_distance_m of
// the target, or when no step gets closer: within half a step of it, or
// stuck before a passage too narrow for any of its headings (the episode
// generators drop such episodes).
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

 private:
  sim::GeodesicPlanner& planner_;
  double stop_distance_m_;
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
