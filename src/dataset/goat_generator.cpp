#include "stegnav/dataset/goat_generator.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "dataset/goat_targets.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/dataset/camera_rotation.hpp"
#include "stegnav/sim/geodesic.hpp"

namespace stegnav::dataset {
namespace {

int uniform_int(std::mt19937_64* rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(*rng); }

template <typename T>
const T& pick(const std::vector<T>& items, std::mt19937_64* rng) {
  return items[static_cast<size_t>(uniform_int(rng, 0, static_cast<int>(items.size()) - 1))];
}

// Plans the subtasks of episodes, keeping the modality mix of the whole file.
class EpisodePlanner {
 public:
  EpisodePlanner(GoatTargets* targets, const GoatGeneratorConfig& config, std::mt19937_64* rng)
      : targets_(*targets), config_(config), rng_(rng) {}

  // One episode's subtasks; the file's modality counts change on commit().
  std::vector<Subtask> plan() {
    const std::vector<std::string> pool = draw_pool();
    described_.clear();
    shown_.clear();
    pending_ = count_;
    pending_total_ = total_;
    std::vector<Subtask> tasks;
    const int n = uniform_int(rng_, config_.min_subtasks, config_.max_subtasks);
    for (int i = 0; i < n; ++i) tasks.push_back(subtask(pick(pool, rng_)));
    return tasks;
  }
  void commit() {
    count_ = pending_;
    total_ = pending_total_;
  }

 private:
  std::vector<std::string> draw_pool() {
    std::vector<std::string> categories = targets_.categories();
    std::shuffle(categories.begin(), categories.end(), *rng_);
    const int k = std::min(uniform_int(rng_, config_.min_targets, config_.max_targets),
                           static_cast<int>(categories.size()));
    categories.resize(static_cast<size_t>(k));
    return categories;
  }

  // The share's weight, nudged up when the file has too few of the modality so far.
  double weight(Modality m) const {
    const double target = m == Modality::object        ? config_.object_share
                          : m == Modality::description ? config_.description_share
                                                       : config_.image_share;
    const double share =
        pending_total_ == 0 ? target : double(pending_.count(m) ? pending_.at(m) : 0) / pending_total_;
    return std::max(0.02, target * (1.0 + 3.0 * (target - share)));
  }

  Subtask subtask(const std::string& category) {
    std::set<Modality> ruled_out;
    if (featured_description(category) == nullptr) ruled_out.insert(Modality::description);
    while (true) {
      std::vector<Modality> options;
      std::vector<double> weights;
      for (Modality m : kModalities) {
        if (ruled_out.count(m) > 0) continue;
        options.push_back(m);
        weights.push_back(weight(m));
      }
      const Modality m = options[std::discrete_distribution<size_t>(weights.begin(), weights.end())(*rng_)];
      Subtask task{category, m, {}, -1};
      if (m == Modality::description) task.object_id = featured_description(category)->id;
      if (m == Modality::image) {
        const SceneGoal* shown = featured_image(category);
        if (shown == nullptr) {
          ruled_out.insert(Modality::image);
          continue;
        }
        task.object_id = shown->id;
        task.image_index = uniform_int(rng_, 0, static_cast<int>(targets_.images(*shown, rng_).size()) - 1);
      }
      ++pending_[m];
      ++pending_total_;
      return task;
    }
  }

  // The episode's described instance of a category: drawn once, nullptr when none is unique.
  const SceneGoal* featured_description(const std::string& category) {
    if (described_.count(category)) return described_[category];
    std::vector<const SceneGoal*> options;
    for (const SceneGoal* goal : targets_.goals_of(category)) {
      if (!targets_.description(*goal).empty()) options.push_back(goal);
    }
    return described_[category] = options.empty() ? nullptr : pick(options, rng_);
  }

  // The episode's shown instance: the described one when it has images, else
  // another with images; nullptr when none has (up to 3 instances rendered).
  const SceneGoal* featured_image(const std::string& category) {
    if (shown_.count(category)) return shown_[category];
    std::vector<const SceneGoal*> options = targets_.goals_of(category);
    std::shuffle(options.begin(), options.end(), *rng_);
    const SceneGoal* described = featured_description(category);
    if (described != nullptr) {
      options.erase(std::remove(options.begin(), options.end(), described), options.end());
      options.insert(options.begin(), described);
    }
    const SceneGoal* shown = nullptr;
    for (size_t i = 0; i < options.size() && i < 3 && shown == nullptr; ++i) {
      if (!targets_.images(*options[i], rng_).empty()) shown = options[i];
    }
    return shown_[category] = shown;
  }

  GoatTargets& targets_;
  const GoatGeneratorConfig& config_;
  std::mt19937_64* rng_;
  std::map<Modality, size_t> count_, pending_;  // committed episodes; with the one being planned
  size_t total_ = 0, pending_total_ = 0;
  std::map<std::string, const SceneGoal*> described_, shown_;  // this episode's featured instances
};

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

std::optional<AgentPose> draw_start(const GenerationScene& scene, const std::vector<Vec3f>& first_goal,
                                    const GoatGeneratorConfig& config, sim::GeodesicPlanner* planner,
                                    std::mt19937_64* rng) {
  for (int attempt = 0; attempt < config.start_tries; ++attempt) {
    const Vec3f p = scene.grid().position_of(pick(scene.island_nodes(), rng));
    const std::optional<double> d0 = planner->distance_to_nearest(p, first_goal);
    if (!d0 || *d0 < config.min_start_distance_m) continue;
    const double yaw = std::uniform_real_distribution<double>(-180.0, 180.0)(*rng);
    return AgentPose{p, camera_rotation_xyzw(yaw, 0.0)};
  }
  return std::nullopt;
}

// Every subtask has a view point reachable from the start (a bug otherwise:
// all goals are on the start's island).
void check_reachable(const GenerationScene& scene, const GoatFile& file, const GoatEpisode& episode) {
  const std::vector<float> field = sim::grid_distance_field(scene.grid(), scene.grid().node_at(episode.start.position_m));
  for (size_t t = 0; t < episode.tasks.size(); ++t) {
    bool reachable = false;
    for (const Vec3f& p : view_point_positions(accepted_instances(file, episode, t))) {
      const sim::NavNodeId node = scene.grid().node_at(p);
      reachable = reachable || (node != sim::kNoNavNode && std::isfinite(field[node]));
    }
    STEGNAV_CHECK(reachable, cat(scene.scene_id(), ": episode ", episode.episode_id.str(), ": subtask ", t,
                                 " has no view point reachable from the start"));
  }
}

// Whether the oracle solves the episode alone in a file with its goals.
// (its records are appended to report->oracle_records when it does).
bool oracle_solves(const GenerationScene& scene, const GoatEpisode& episode, const GoatGeneratorConfig& config,
                   GoatTargets* targets, std::mt19937_64* rng, GoatGenerationReport* report) {
  GoatFile file;
  file.episodes = {episode};
  file.goals = used_goals(scene, file.episodes, targets, rng);
  const std::vector<SubtaskRecord> records = run_oracle(file, episode, scene.grid(), config.oracle);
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
                                        GoatTargets* targets, sim::GeodesicPlanner* geodesic, std::mt19937_64* rng,
                                        GoatGenerationReport* report) {
  for (int plan = 0; plan < config.plan_tries; ++plan) {
    episode.tasks = planner->plan();
    const std::vector<Vec3f> first_goal = first_goal_points(*targets, episode.tasks.front());
    const int starts = config.verify_with_oracle ? config.oracle_tries : 1;
    for (int s = 0; s < starts; ++s) {
      const std::optional<AgentPose> start = draw_start(scene, first_goal, config, geodesic, rng);
      if (!start) break;
      episode.start = *start;
      if (!config.verify_with_oracle || oracle_solves(scene, episode, config, targets, rng, report)) {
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
}

GoatFile generate_goat_file(const GenerationScene& scene, const GoatGeneratorConfig& config, std::uint64_t seed,
                            const ImageSink& images, GoatGenerationReport* report) {
  config.validate();
  std::mt19937_64 rng(seed);
  GoatTargets targets(scene, config.images, images);
  if (targets.categories().empty()) throw Error(cat(scene.scene_id(), ": no goal to make episodes of"));
  EpisodePlanner planner(&targets, config, &rng);
  sim::GeodesicPlanner geodesic(scene.grid());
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
  for (const GoatEpisode& episode : file.episodes) check_reachable(scene, file, episode);
  made.images = targets.images_rendered();
  made.image_seconds = targets.image_seconds();
  made.describable = targets.describable();
  if (report != nullptr) *report = std::move(made);
  return file;
}

}  // namespace stegnav::dataset
