#include "stegnav/dataset/objectnav_generator.hpp"

#include <random>

#include "stegnav/core/error.hpp"
#include "stegnav/dataset/camera_rotation.hpp"
#include "stegnav/scene/category_names.hpp"

namespace stegnav::dataset {
namespace {

// The six categories the scene has goals of.
std::vector<std::string> present_categories(const GenerationScene& scene) {
  std::vector<std::string> present;
  for (const char* category : kObjectNavCategories) {
    if (!scene.goals_of(scene::objectnav_scene_category(category)).empty()) present.push_back(category);
  }
  return present;
}

// The least used category so far (ties: the first in ObjectNav's order).
std::string least_used(const std::vector<std::string>& present, const std::map<std::string, size_t>& counts) {
  std::string best = present.front();
  for (const std::string& category : present) {
    const size_t n = counts.count(category) ? counts.at(category) : 0;
    const size_t b = counts.count(best) ? counts.at(best) : 0;
    if (n < b) best = category;
  }
  return best;
}

std::vector<ObjectNavGoal> category_goals(const GenerationScene& scene, const std::string& category) {
  std::vector<ObjectNavGoal> goals;
  // the scene names ObjectNav's tv_monitor "tv" (HM3D-Semantics' raw name)
  for (const SceneGoal* goal : scene.goals_of(scene::objectnav_scene_category(category))) {
    goals.push_back({goal->object->id, goal->id.str(), category, goal->visibility->box().center_m(),
                     goal->view_points});
  }
  return goals;
}

// Whether the oracle reaches the episode's goal.
bool oracle_solves(const std::string& key, const std::vector<ObjectNavGoal>& goals, const ObjectNavEpisode& episode,
                   const ObjectNavGeneratorConfig& config, sim::NavMeshQuery* navmesh,
                   ObjectNavGenerationReport* report) {
  ObjectNavFile file;
  file.goals_by_category[key] = goals;
  const std::vector<SubtaskRecord> records = run_oracle(file, episode, navmesh, config.oracle);
  if (!all_succeed(records, success_protocol("goat-official"))) {
    ++report->rejected;
    return false;
  }
  report->oracle_records.insert(report->oracle_records.end(), records.begin(), records.end());
  return true;
}

// Draws a start; fills the episode's pose and distances, false when none qualifies.
bool draw_start(const GenerationScene& scene, const std::string& key, const std::vector<ObjectNavGoal>& goals,
                const ObjectNavGeneratorConfig& config, sim::NavMeshQuery* planner, std::mt19937_64* rng,
                ObjectNavEpisode* episode, ObjectNavGenerationReport* report) {
  std::vector<Vec3f> points;
  std::vector<size_t> owner;
  for (size_t g = 0; g < goals.size(); ++g) {
    for (const ViewPoint& view : goals[g].view_points) {
      points.push_back(view.agent_state.position_m);
      owner.push_back(g);
    }
  }
  for (int attempt = 0; attempt < config.start_tries; ++attempt) {
    const std::optional<Vec3f> drawn = planner->random_point(rng, scene.island());
    if (!drawn) continue;
    const Vec3f p = *drawn;
    size_t nearest = 0;
    const std::optional<double> d = planner->distance_to_nearest(p, points, &nearest);
    if (!d || *d < config.min_geodesic_m || *d > config.max_geodesic_m) continue;
    const double yaw = std::uniform_real_distribution<double>(-180.0, 180.0)(*rng);
    episode->start = {p, camera_rotation_xyzw(yaw, 0.0)};
    episode->geodesic_distance_m = *d;
    episode->euclidean_distance_m = (points[nearest] - p).norm();
    episode->closest_goal_object_id = goals[owner[nearest]].object_id;
    if (!config.verify_with_oracle || oracle_solves(key, goals, *episode, config, planner, report)) return true;
  }
  return false;
}

}  // namespace

ObjectNavFile generate_objectnav_file(const GenerationScene& scene, const ObjectNavGeneratorConfig& config,
                                      std::uint64_t seed, std::map<std::string, size_t>* category_counts,
                                      ObjectNavGenerationReport* report) {
  ObjectNavGenerationReport made;
  if (config.episodes < 1) throw Error(cat("objectnav.episodes = ", config.episodes, ": must be >= 1"));
  const std::vector<std::string> present = present_categories(scene);
  if (present.empty()) {
    throw Error(cat(scene.scene_id(), ": none of ObjectNav's six categories has a reachable instance"));
  }
  std::mt19937_64 rng(seed);
  sim::NavMeshQuery planner(scene.navmesh());
  ObjectNavFile file;
  for (int e = 0; e < config.episodes; ++e) {
    ObjectNavEpisode episode;
    episode.episode_id = EpisodeId(std::to_string(e));
    episode.scene_id = scene.scene_id();
    episode.scene_dataset_config = config.scene_dataset_config;
    episode.object_category = least_used(present, *category_counts);
    const std::string key = goal_key(scene.scene_id(), episode.object_category);
    if (!file.goals_by_category.count(key)) file.goals_by_category[key] = category_goals(scene, episode.object_category);
    if (!draw_start(scene, key, file.goals_by_category[key], config, &planner, &rng, &episode, &made)) {
      throw Error(cat(scene.scene_id(), ": episode ", e, ": no start within [", config.min_geodesic_m, ", ",
                      config.max_geodesic_m, "] m of a ", episode.object_category));
    }
    ++(*category_counts)[episode.object_category];
    file.episodes.push_back(std::move(episode));
  }
  if (report != nullptr) *report = std::move(made);
  return file;
}

}  // namespace stegnav::dataset
