#pragma once
// A scripted oracle: walks a shortest path to the goal with the agent's
// own discrete actions and stops there, to check that episodes can be
// solved and that the metrics reward it (SR 1, SPL near 1). It sees the
// ground truth (view points, the navmesh): a reference, not an agent.
//
// For each subtask it plans, with plan_actions (A* over the body's
// move_forward / turn_left / turn_right on the navmesh), the shortest action
// sequence from where the previous subtask stopped to within
// stop_distance_m (geodesic) of a view point of any accepted instance, plays
// it on an AgentBody and calls subtask_stop. A plain "turn towards the next
// corner of the geodesic, step" follower gets stuck before passages the
// straight path hugs but 0.25 m steps at the start's 12 headings cannot
// pass without touching a wall; the planner finds the way the body can
// take, or none.
#include <vector>

#include "stegnav/dataset/action_planner.hpp"
#include "stegnav/dataset/goat_episode.hpp"
#include "stegnav/dataset/metrics.hpp"
#include "stegnav/dataset/objectnav_episode.hpp"
#include "stegnav/sim/agent_body.hpp"

namespace stegnav::dataset {

struct OracleConfig {
  sim::AgentBodyConfig body;     // step and turn amounts (GOAT-Bench: 0.25 m, 30 degrees)
  double stop_distance_m = 0.2;  // how close to a view point it walks (inside goat-official's 0.25 m)
  int max_steps = 500;           // actions a subtask, stop included
  size_t max_expansions = 100000;  // the planner's search budget a subtask
};

// Runs the oracle through an episode, subtask after subtask (each starts
// where the previous one stopped), and records what the metrics need; it
// walks and measures with `navmesh` (the caller's thread's query).
std::vector<SubtaskRecord> run_oracle(const GoatFile& file, const GoatEpisode& episode, sim::NavMeshQuery* navmesh,
                                      const OracleConfig& config);
std::vector<SubtaskRecord> run_oracle(const ObjectNavFile& file, const ObjectNavEpisode& episode,
                                      sim::NavMeshQuery* navmesh, const OracleConfig& config);
// True when every record succeeds under the protocol.
bool all_succeed(const std::vector<SubtaskRecord>& records, const SuccessProtocol& protocol);

}  // namespace stegnav::dataset
