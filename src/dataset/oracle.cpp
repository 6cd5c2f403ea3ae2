#include "stegnav/dataset/oracle.hpp"

#include <algorithm>
#include <limits>

#include "stegnav/core/error.hpp"

namespace stegnav::dataset {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// One subtask: plans the body's actions to the goals, plays them, stops.
SubtaskRecord run_subtask(sim::AgentBody* body, const std::vector<Vec3f>& goals, const OracleConfig& config) {
  sim::NavMeshQuery* geodesic = &body->navmesh();
  SubtaskRecord record;
  const std::optional<double> d0 = geodesic->distance_to_nearest(body->state().position_m, goals);
  STEGNAV_CHECK(d0.has_value(), "oracle: the subtask's goal is unreachable");
  record.d0_m = std::max(*d0, 1e-6);
  const double walked_before = body->path_length_m();
  ActionPlanConfig plan_config;
  plan_config.goal_radius_m = config.stop_distance_m;
  plan_config.max_expansions = config.max_expansions;
  // no plan: it gives up where it stands
  const std::vector<Action> actions = plan_actions(*body, goals, plan_config).value_or(std::vector<Action>{});
  for (Action action : actions) {
    if (record.steps + 1 >= config.max_steps) break;  // keep one step for the stop
    body->apply(action);
    ++record.steps;
  }
  ++record.steps;  // subtask_stop
  record.called_stop = true;
  record.path_length_m = body->path_length_m() - walked_before;
  record.stop_distance_m = geodesic->distance_to_nearest(body->state().position_m, goals).value_or(kInfinity);
  return record;
}

sim::AgentBody start_body(sim::NavMeshQuery* navmesh, const OracleConfig& config, const AgentPose& start) {
  sim::AgentState state;
  state.position_m = start.position_m;
  state.yaw_deg = yaw_deg_from_quat(quat_from_xyzw(start.rotation_xyzw));
  return sim::AgentBody(navmesh, config.body, state);
}

}  // namespace

bool all_succeed(const std::vector<SubtaskRecord>& records, const SuccessProtocol& protocol) {
  for (const SubtaskRecord& record : records) {
    if (!score_subtask(record, protocol).success) return false;
  }
  return true;
}

std::vector<SubtaskRecord> run_oracle(const GoatFile& file, const GoatEpisode& episode, sim::NavMeshQuery* navmesh,
                                      const OracleConfig& config) {
  sim::AgentBody body = start_body(navmesh, config, episode.start);
  std::vector<SubtaskRecord> records;
  for (size_t t = 0; t < episode.tasks.size(); ++t) {
    SubtaskRecord record =
        run_subtask(&body, view_point_positions(accepted_instances(file, episode, t)), config);
    record.scene_id = episode.scene_id;
    record.episode_id = episode.episode_id;
    record.subtask_index = static_cast<int>(t);
    record.modality = episode.tasks[t].modality;
    records.push_back(record);
  }
  return records;
}

std::vector<SubtaskRecord> run_oracle(const ObjectNavFile& file, const ObjectNavEpisode& episode,
                                      sim::NavMeshQuery* navmesh, const OracleConfig& config) {
  sim::AgentBody body = start_body(navmesh, config, episode.start);
  std::vector<Vec3f> goals;
  for (const ObjectNavGoal& goal : episode_goals(file, episode)) {
    for (const ViewPoint& view : goal.view_points) goals.push_back(view.agent_state.position_m);
  }
  SubtaskRecord record = run_subtask(&body, goals, config);
  record.scene_id = episode.scene_id;
  record.episode_id = episode.episode_id;
  return {record};
}

}  // namespace stegnav::dataset
