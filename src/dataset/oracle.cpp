#include "stegnav/dataset/oracle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "stegnav/core/error.hpp"

namespace stegnav::dataset {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Suffix lengths: rest[i] = length of path[i..end].
std::vector<double> suffix_lengths(const std::vector<Vec3f>& path) {
  std::vector<double> rest(path.size(), 0.0);
  for (size_t i = path.size() - 1; i-- > 0;) rest[i] = rest[i + 1] + (path[i + 1] - path[i]).norm();
  return rest;
}

// Predicted remaining length after stepping to q (node q_node): straight to
// the path's next waypoint, or to one of the two after it when that segment
// is walkable (past a corner), then along the rest of the path.
double remaining_after(const sim::NavGrid& grid, const std::vector<Vec3f>& path, const std::vector<double>& rest,
                       sim::NavNodeId q_node, const Vec3f& q) {
  double best = kInfinity;
  for (size_t i = 1; i < path.size() && i <= 3; ++i) {
    if (i > 1 && !grid.segment_walkable(q_node, q, path[i])) continue;
    const Vec3f flat(q.x() - path[i].x(), 0.0f, q.z() - path[i].z());
    best = std::min(best, flat.norm() + rest[i]);
  }
  return best;
}

// Drops the target and the view points within kPocket_m of it: when the
// oracle is stuck before a target, its neighbours are in the same pocket.
constexpr float kPocket_m = 0.75f;
void drop_pocket(std::vector<Vec3f>* open, const Vec3f& target) {
  open->erase(std::remove_if(open->begin(), open->end(),
                             [&](const Vec3f& p) { return (p - target).norm() <= kPocket_m; }),
              open->end());
}

// One subtask: walks to the nearest of `goals`; when stuck before it, on to
// the nearest view point outside its pocket. Returns the subtask's record.
SubtaskRecord run_subtask(sim::AgentBody* body, const std::vector<Vec3f>& goals, sim::GeodesicPlanner* planner,
                          const OracleConfig& config) {
  SubtaskRecord record;
  size_t nearest = 0;
  const std::optional<double> d0 = planner->distance_to_nearest(body->state().position_m, goals, &nearest);
  STEGNAV_CHECK(d0.has_value(), "oracle: the subtask's goal is unreachable");
  record.d0_m = std::max(*d0, 1e-6);
  const double walked_before = body->path_length_m();
  std::vector<Vec3f> open = goals;
  Vec3f target = goals[nearest];
  GeodesicFollower follower(planner, config.stop_distance_m);
  while (record.steps < config.max_steps) {
    const Action action = follower.next_action(*body, target);
    if (action == Action::subtask_stop && follower.stuck()) {
      drop_pocket(&open, target);
      if (!open.empty() && planner->distance_to_nearest(body->state().position_m, open, &nearest)) {
        target = open[nearest];
        continue;  // choosing another target is no action
      }
    }
    ++record.steps;
    if (action == Action::subtask_stop) {
      record.called_stop = true;
      break;
    }
    body->apply(action);
  }
  record.path_length_m = body->path_length_m() - walked_before;
  record.stop_distance_m = planner->distance_to_nearest(body->state().position_m, goals).value_or(kInfinity);
  return record;
}

sim::AgentBody start_body(const sim::NavGrid& grid, const OracleConfig& config, const AgentPose& start) {
  sim::AgentState state;
  state.position_m = start.position_m;
  state.yaw_deg = yaw_deg_from_quat(quat_from_xyzw(start.rotation_xyzw));
  return sim::AgentBody(grid, config.body, state);
}

}  // namespace

GeodesicFollower::GeodesicFollower(sim::GeodesicPlanner* planner, double stop_distance_m)
    : planner_(*planner), stop_distance_m_(stop_distance_m) {}

const std::vector<Vec3f>& GeodesicFollower::path_from(const sim::AgentBody& body, const Vec3f& target_m) {
  const Vec3f& p = body.state().position_m;
  if (!path_.empty() && target_m == path_target_) {
    if (p == path_start_) return path_;
    // keep the plan while its next waypoint stays in straight reach,
    // skipping those the agent can already cut to
    const sim::NavGrid& grid = planner_.grid();
    while (path_.size() > 2 && grid.segment_walkable(body.node(), p, path_[2])) path_.erase(path_.begin() + 1);
    if (grid.segment_walkable(body.node(), p, path_[1])) {
      path_[0] = p;
      path_start_ = p;
      rest_ = suffix_lengths(path_);
      return path_;
    }
  }
  path_ = planner_.shortest_path(p, target_m);
  rest_ = path_.empty() ? std::vector<double>{} : suffix_lengths(path_);
  path_start_ = p;
  path_target_ = target_m;
  return path_;
}

std::optional<int> GeodesicFollower::best_turns(const sim::AgentBody& body, bool by_field) {
  const sim::NavGrid& grid = planner_.grid();
  const sim::AgentBodyConfig& c = body.config();
  const Vec3f& p = body.state().position_m;
  const int headings = std::max(1, static_cast<int>(std::lround(360.0 / c.turn_deg)));
  const double now = by_field ? field_[body.node()] : rest_.front();
  std::optional<int> best;
  double best_score = now - 1e-3;  // a step must get closer
  for (int k = 0; k < headings; ++k) {
    const int turns = k <= headings / 2 ? k : k - headings;  // > 0 left, < 0 right
    const Vec3f q = p + static_cast<float>(c.forward_step_m) * heading_from_yaw_deg(body.state().yaw_deg + turns * c.turn_deg);
    const sim::NavNodeId q_node = grid.walk_segment(body.node(), p, q);
    if (q_node == sim::kNoNavNode) continue;
    const double score = by_field ? field_[q_node] : remaining_after(grid, path_, rest_, q_node, q);
    if (score < best_score) {
      best_score = score;
      best = turns;
    }
  }
  return best;
}

Action GeodesicFollower::next_action(const sim::AgentBody& body, const Vec3f& target_m) {
  stuck_ = false;
  const std::vector<Vec3f>& path = path_from(body, target_m);
  if (path.size() < 2 || rest_.front() <= stop_distance_m_) return Action::subtask_stop;
  // by the quick prediction along the path; past corners it misjudges, by
  // the grid distance to the target (not within a step of it, where the two
  // measures could send it to and fro)
  std::optional<int> turns = best_turns(body, false);
  if (!turns && rest_.front() > body.config().forward_step_m) {
    if (field_.empty() || target_m != field_target_) {
      field_ = planner_.distance_field(target_m);
      field_target_ = target_m;
    }
    turns = best_turns(body, true);
  }
  if (!turns) {  // no step gets closer
    stuck_ = rest_.front() > body.config().forward_step_m;
    return Action::subtask_stop;
  }
  if (*turns == 0) return Action::move_forward;
  return *turns > 0 ? Action::turn_left : Action::turn_right;
}

bool all_succeed(const std::vector<SubtaskRecord>& records, const SuccessProtocol& protocol) {
  for (const SubtaskRecord& record : records) {
    if (!score_subtask(record, protocol).success) return false;
  }
  return true;
}

std::vector<SubtaskRecord> run_oracle(const GoatFile& file, const GoatEpisode& episode, const sim::NavGrid& grid,
                                      const OracleConfig& config) {
  sim::GeodesicPlanner planner(grid);
  sim::AgentBody body = start_body(grid, config, episode.start);
  std::vector<SubtaskRecord> records;
  for (size_t t = 0; t < episode.tasks.size(); ++t) {
    SubtaskRecord record =
        run_subtask(&body, view_point_positions(accepted_instances(file, episode, t)), &planner, config);
    record.scene_id = episode.scene_id;
    record.episode_id = episode.episode_id;
    record.subtask_index = static_cast<int>(t);
    record.modality = episode.tasks[t].modality;
    records.push_back(record);
  }
  return records;
}

std::vector<SubtaskRecord> run_oracle(const ObjectNavFile& file, const ObjectNavEpisode& episode,
                                      const sim::NavGrid& grid, const OracleConfig& config) {
  sim::GeodesicPlanner planner(grid);
  sim::AgentBody body = start_body(grid, config, episode.start);
  std::vector<Vec3f> goals;
  for (const ObjectNavGoal& goal : episode_goals(file, episode)) {
    for (const ViewPoint& view : goal.view_points) goals.push_back(view.agent_state.position_m);
  }
  SubtaskRecord record = run_subtask(&body, goals, &planner, config);
  record.scene_id = episode.scene_id;
  record.episode_id = episode.episode_id;
  return {record};
}

}  // namespace stegnav::dataset
