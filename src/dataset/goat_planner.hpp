#pragma once
// Drawing the subtasks of GOAT episodes (goat_generator.hpp explains the
// rules): a pool of categories an episode, a modality a subtask with the
// file's mix kept near the target shares, the episode's featured instances.
#include <map>
#include <random>
#include <string>
#include <vector>

#include "goat_targets.hpp"
#include "stegnav/dataset/goat_generator.hpp"

namespace stegnav::dataset {

int uniform_int(std::mt19937_64* rng, int lo, int hi);

template <typename T>
const T& pick(const std::vector<T>& items, std::mt19937_64* rng) {
  return items[static_cast<size_t>(uniform_int(rng, 0, static_cast<int>(items.size()) - 1))];
}

class EpisodePlanner {
 public:
  EpisodePlanner(GoatTargets* targets, const GoatGeneratorConfig& config, std::mt19937_64* rng)
      : targets_(*targets), config_(config), rng_(rng) {}

  // One episode's subtasks, all on one storey (drawn by its goal count);
  // the file's modality counts change on commit().
  std::vector<Subtask> plan();
  void commit();
  int storey() const { return storey_; }  // the last plan's

 private:
  int draw_storey();
  // The category's goals on the episode's storey.
  std::vector<const SceneGoal*> storey_goals(const std::string& category) const;
  std::vector<std::string> draw_pool();
  // The share's weight, nudged up when the file has too few of the modality so far.
  double weight(Modality m) const;
  Subtask subtask(const std::string& category);
  // The episode's described instance of a category: drawn once, nullptr when none is unique.
  const SceneGoal* featured_description(const std::string& category);
  // The episode's shown instance: the described one when it has images, else
  // another with images; nullptr when none has (up to 3 instances rendered).
  const SceneGoal* featured_image(const std::string& category);

  GoatTargets& targets_;
  const GoatGeneratorConfig& config_;
  std::mt19937_64* rng_;
  std::map<Modality, size_t> count_, pending_;  // committed episodes; with the one being planned
  size_t total_ = 0, pending_total_ = 0;
  std::map<std::string, const SceneGoal*> described_, shown_;  // this episode's featured instances
  int storey_ = 0;
};

}  // namespace stegnav::dataset
