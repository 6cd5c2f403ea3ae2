#include "goat_planner.hpp"

#include <algorithm>
#include <set>

namespace stegnav::dataset {

int uniform_int(std::mt19937_64* rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(*rng); }

std::vector<Subtask> EpisodePlanner::plan() {
  storey_ = draw_storey();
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

void EpisodePlanner::commit() {
  count_ = pending_;
  total_ = pending_total_;
}

int EpisodePlanner::draw_storey() {
  const GenerationScene& scene = targets_.scene();
  if (scene.storeys() < 2) return 0;
  std::vector<double> goals(static_cast<size_t>(scene.storeys()), 0.0);
  for (const std::string& category : targets_.categories()) {
    for (const SceneGoal* goal : targets_.goals_of(category)) goals[static_cast<size_t>(scene.storey_of(*goal))] += 1.0;
  }
  return static_cast<int>(std::discrete_distribution<size_t>(goals.begin(), goals.end())(*rng_));
}

std::vector<const SceneGoal*> EpisodePlanner::storey_goals(const std::string& category) const {
  std::vector<const SceneGoal*> goals;
  for (const SceneGoal* goal : targets_.goals_of(category)) {
    if (targets_.scene().storey_of(*goal) == storey_) goals.push_back(goal);
  }
  return goals;
}

std::vector<std::string> EpisodePlanner::draw_pool() {
  std::vector<std::string> categories;
  for (const std::string& category : targets_.categories()) {
    if (!storey_goals(category).empty()) categories.push_back(category);
  }
  std::shuffle(categories.begin(), categories.end(), *rng_);
  const int k =
      std::min(uniform_int(rng_, config_.min_targets, config_.max_targets), static_cast<int>(categories.size()));
  categories.resize(static_cast<size_t>(k));
  return categories;
}

double EpisodePlanner::weight(Modality m) const {
  const double target = m == Modality::object        ? config_.object_share
                        : m == Modality::description ? config_.description_share
                                                     : config_.image_share;
  const double share = pending_total_ == 0 ? target : double(pending_.count(m) ? pending_.at(m) : 0) / pending_total_;
  return std::max(0.02, target * (1.0 + 3.0 * (target - share)));
}

Subtask EpisodePlanner::subtask(const std::string& category) {
  std::set<Modality> ruled_out;
  if (featured_description(category) == nullptr) ruled_out.insert(Modality::description);
  while (true) {
    // draw among the modalities still possible for the category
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

const SceneGoal* EpisodePlanner::featured_description(const std::string& category) {
  if (described_.count(category)) return described_[category];
  std::vector<const SceneGoal*> options;
  for (const SceneGoal* goal : storey_goals(category)) {
    if (!targets_.description(*goal).empty()) options.push_back(goal);
  }
  return described_[category] = options.empty() ? nullptr : pick(options, rng_);
}

const SceneGoal* EpisodePlanner::featured_image(const std::string& category) {
  if (shown_.count(category)) return shown_[category];
  // the described instance first, then the others in random order
  std::vector<const SceneGoal*> options = storey_goals(category);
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

}  // namespace stegnav::dataset
