#pragma once
// The targets a scene offers GOAT episodes: per goal instance its unique
// description (if any) and its image goals, rendered the first time they
// are asked for and kept.
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "stegnav/dataset/descriptions.hpp"
#include "stegnav/dataset/generation_scene.hpp"
#include "stegnav/dataset/image_goals.hpp"
#include "stegnav/sim/renderer.hpp"

namespace stegnav::dataset {

class GoatTargets {
 public:
  GoatTargets(const GenerationScene& scene, const ImageGoalConfig& images, ImageSink sink);

  const GenerationScene& scene() const { return scene_; }
  const std::vector<std::string>& categories() const { return categories_; }
  const std::vector<const SceneGoal*>& goals_of(const std::string& category) const;
  // "" when the instance has no unique description.
  const std::string& description(const SceneGoal& goal) const;
  // Renders on first use; empty when no camera qualifies.
  const std::vector<ImageGoal>& images(const SceneGoal& goal, std::mt19937_64* rng);
  // Whether images() was asked for this goal (so the file lists its images).
  bool has_rendered(const SceneGoal& goal) const { return images_.count(&goal) > 0; }

  size_t describable() const;
  size_t images_rendered() const { return rendered_; }
  double image_seconds() const { return image_seconds_; }

 private:
  const GenerationScene& scene_;
  ImageGoalConfig config_;
  ImageSink sink_;
  std::unique_ptr<sim::Renderer> renderer_;
  std::vector<std::string> categories_;
  std::map<std::string, std::vector<const SceneGoal*>> by_category_;
  std::map<const SceneGoal*, std::string> descriptions_;
  std::map<const SceneGoal*, std::vector<ImageGoal>> images_;
  size_t rendered_ = 0;
  double image_seconds_ = 0.0;
};

}  // namespace stegnav::dataset
