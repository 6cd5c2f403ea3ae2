#include "stegnav/dataset/goat_generator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "goat_planner.hpp"
#include "goat_targets.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/json_node.hpp"
#include "stegnav/dataset/camera_rotation.hpp"

namespace stegnav::dataset {
namespace {

// a start is within this of its storey's floor height
constexpr float kStartFloorBand_m = 0.3f;

GoalInstance goal_instance(const SceneGoal& goal, GoatTargets* targets, std::mt19937_64* rng) {
  GoalInstance instance;
  instance.object_category = goal.object->category;
  instance.object_id = goal.id;
  instance.position_m = goal.visibility->box().center_m();
  instance.lang_desc = targets->description(goal);
  instance.view_points = goal.view_points;
  if (targets->has_rendered(goal)) instance.image_goals = targets->images(goal, rng);
  return instance;
}

// The goals of every category the episodes use.
GoalsByKey used_goals(const GenerationScene& scene, const std::vector<GoatEpisode>& episodes, GoatTargets* targets,
                      std::mt19937_64* rng) {
  GoalsByKey goals;
  for (const GoatEpisode& episode : episodes) {
    for (const Subtask& task : episode.tasks) {
      const std::string key = goal_key(scene.scene_id(), task.object_category);
      if (goals.count(key)) continue;
      for (const SceneGoal* goal : targets->goals_of(task.object_category)) {
        goals[key].push_back(goal_instance(*goal, targets, rng));
      }
    }
  }
  return goals;
}

// The view points of the first subtask's accepted instances.
std::vector<Vec3f> first_goal_points(const GoatTargets& targets, const Subtask& task) {
  std::vector<Vec3f> points;
  for (const SceneGoal* goal : targets.goals_of(task.object_category)) {
    if (task.modality != Modality::object && goal->id != task.object_id) continue;
    for (const ViewPoint& view : goal->view_points) points.push_back(view.agent_state.position_m);
  }
  return points;
}

// The start as the file will hold it (5 decimals), so that the oracle
// verifies the start the evaluation reads: a step that grazes a wall can go
// either way for a start a few micrometres off.
AgentPose written_start(const Vec3f& p, double yaw_deg) {
  QuatXyzw rotation = camera_rotation_xyzw(yaw_deg, 0.0);
  for (double& c : rotation) c = round5(c);
  const Vec3f written(static_cast<float>(round5(p.x())), static_cast<float>(round5(p.y())),
                      static_cast<float>(round5(p.z())));
  return AgentPose{written, rotation};
}

// A start on the episode's storey at least min_start_distance_m from the
// first goal, not in a straight line to it when any of start_tries draws
// allows (min_geodesic_to_euclidean); in a house where none does (a single
// room), the first start far enough.
std::optional<AgentPose> draw_start(const GenerationScene& scene, int storey, const std::vector<Vec3f>& first_goal,
                                    const GoatGeneratorConfig& config, sim::NavMeshQuery* navmesh,
                                    std::mt19937_64* rng) {
  std::optional<AgentPose> straight;  // far enough, but in a straight line to the goal
  for (int attempt = 0; attempt < config.start_tries; ++attempt) {
    const std::optional<Vec3f> drawn = navmesh->random_point(rng, scene.island());
    if (!drawn) continue;
    const Vec3f p = *drawn;
    // on the episode's floor: not on its stairs, not on another storey
    if (scene.storey_at(p.y()) != storey || std::abs(p.y() - scene.floor_y(storey)) > kStartFloorBand_m) continue;
    const std::optional<double> d0 = navmesh->distance_to_nearest(p, first_goal);
    if (!d0 || *d0 < config.min_start_distance_m) continue;
    const double yaw = std::uniform_real_distribution<double>(-180.0, 180.0)(*rng);
    double euclidean = std::numeric_limits<double>::infinity();
    for (const Vec3f& v : first_goal) euclidean = std::min(euclidean, static_cast<double>((v - p).norm()));
    if (*d0 >= config.min_geodesic_to_euclidean * euclidean) return written_start(p, yaw);
    if (!straight) straight = written_start(p, yaw);
  }
  return straight;
}

// Every subtask has a view point reachable from the start (a bug otherwise:
// all goals are on the start's island).
void check_reachable(const GenerationScene& scene, const GoatFile& file, const GoatEpisode& episode,
                     sim::NavMeshQuery* navmesh) {
  for (size_t t = 0; t < episode.tasks.size(); ++t) {
    const bool reachable =
        navmesh->distance_to_nearest(episode.start.position_m, view_point_positions(accepted_instances(file, episode, t)))
            .has_value();
    STEGNAV_CHECK(reachable, cat(scene.scene_id(), ": episode ", episode.episode_id.str(), ": subtask ", t,
                                 " has no view point reachable from the start"));
  }
}

// Whether the oracle solves the episode alone in a file with its goals.
// (its records are appended to report->oracle_records when it does).
bool oracle_solves(const GenerationScene& scene, const GoatEpisode& episode, const GoatGeneratorConfig& config,
                   GoatTargets* targets, sim::NavMeshQuery* navmesh, std::mt19937_64* rng,
                   GoatGenerationReport* report) {
  GoatFile file;
  file.episodes = {episode};
  file.goals = used_goals(scene, file.episodes, targets, rng);
  const std::vector<SubtaskRecord> records = run_oracle(file, episode, navmesh, config.oracle);
  if (!all_succeed(records, success_protocol("goat-official"))) {
    ++report->rejected;
    return false;
  }
  report->oracle_records.insert(report->oracle_records.end(), records.begin(), records.end());
  return true;
}

// Subtasks and a start, drawn again until the oracle solves them (when asked to).
std::optional<GoatEpisode> draw_episode(GoatEpisode episode, const GenerationScene& scene,
                                        const GoatGeneratorConfig& config, EpisodePlanner* planner,
                                        GoatTargets* targets, sim::NavMeshQuery* geodesic, std::mt19937_64* rng,
                                        GoatGenerationReport* report) {
  for (int plan = 0; plan < config.plan_tries; ++plan) {
    episode.tasks = planner->plan();
    const std::vector<Vec3f> first_goal = first_goal_points(*targets, episode.tasks.front());
    const int starts = config.verify_with_oracle ? config.oracle_tries : 1;
    for (int s = 0; s < starts; ++s) {
      const std::optional<AgentPose> start = draw_start(scene, planner->storey(), first_goal, config, geodesic, rng);
      if (!start) break;
      episode.start = *start;
      if (!config.verify_with_oracle || oracle_solves(scene, episode, config, targets, geodesic, rng, report)) {
        planner->commit();
        return episode;
      }
    }
  }
  return std::nullopt;
}

}  // namespace

void GoatGeneratorConfig::validate() const {
  if (episodes < 1) throw Error(cat("goat.episodes = ", episodes, ": must be >= 1"));
  if (min_subtasks < 1 || max_subtasks < min_subtasks) {
    throw Error(cat("goat.min_subtasks = ", min_subtasks, ", max_subtasks = ", max_subtasks,
                    ": must satisfy 1 <= min <= max"));
  }
  if (min_targets < 1 || max_targets < min_targets) {
    throw Error(cat("goat.min_targets = ", min_targets, ", max_targets = ", max_targets,
                    ": must satisfy 1 <= min <= max"));
  }
  if (!(object_share >= 0 && description_share >= 0 && image_share >= 0) ||
      object_share + description_share + image_share <= 0) {
    throw Error("goat modality shares: must be >= 0 and not all 0");
  }
  if (!(min_geodesic_to_euclidean >= 0.0 && min_geodesic_to_euclidean <= 10.0)) {
    throw Error(cat("goat.min_geodesic_to_euclidean = ", min_geodesic_to_euclidean, ": must be in [0, 10]"));
  }
}

GoatFile generate_goat_file(const GenerationScene& scene, const GoatGeneratorConfig& config, std::uint64_t seed,
                            const ImageSink& images, GoatGenerationReport* report) {
  config.validate();
  std::mt19937_64 rng(seed);
  GoatTargets targets(scene, config.images, images);
  if (targets.categories().empty()) throw Error(cat(scene.scene_id(), ": no goal to make episodes of"));
  EpisodePlanner planner(&targets, config, &rng);
  sim::NavMeshQuery geodesic(scene.navmesh());
  GoatGenerationReport made;
  GoatFile file;
  for (int e = 0; e < config.episodes; ++e) {
    GoatEpisode episode;
    episode.episode_id = EpisodeId(std::to_string(e));
    episode.scene_id = scene.scene_id();
    episode.scene_dataset_config = config.scene_dataset_config;
    std::optional<GoatEpisode> drawn = draw_episode(episode, scene, config, &planner, &targets, &geodesic, &rng, &made);
    if (!drawn) {
      throw Error(cat(scene.scene_id(), ": episode ", e, ": no start found ", config.min_start_distance_m,
                      " m or more from the first goal", config.verify_with_oracle ? " that the oracle solves" : "",
                      " (", config.plan_tries, " draws of subtasks)"));
    }
    file.episodes.push_back(std::move(*drawn));
  }
  file.goals = used_goals(scene, file.episodes, &targets, &rng);
  validate_goat_file(file);
  for (const GoatEpisode& episode : file.episodes) check_reachable(scene, file, episode, &geodesic);
  made.images = targets.images_rendered();
  made.image_seconds = targets.image_seconds();
  made.describable = targets.describable();
  if (report != nullptr) *report = std::move(made);
  return file;
}

}  // namespace stegnav::dataset
