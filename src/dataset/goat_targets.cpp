#include "goat_targets.hpp"

#include <chrono>

namespace stegnav::dataset {
namespace {

// FNV-1a of the scene name, mixed with the object id.
std::uint64_t description_seed(const std::string& scene, std::uint32_t id) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : scene) h = (h ^ c) * 1099511628211ull;
  return (h ^ id) * 1099511628211ull;
}

}  // namespace

GoatTargets::GoatTargets(const GenerationScene& scene, const ImageGoalConfig& images, ImageSink sink)
    : scene_(scene), config_(images), sink_(std::move(sink)) {
  sim::RenderConfig render;
  render.threads = 1;
  renderer_ = sim::make_renderer(sim::RendererKind::embree, scene.caster(), render);
  categories_ = scene.goal_categories();
  for (const std::string& category : categories_) by_category_[category] = scene.goals_of(category);
  const float eye_height = static_cast<float>(scene.config().views.camera_height_m);
  for (const SceneGoal& goal : scene.goals()) {
    // each goal's words drawn from its own seed, so that they do not depend
    // on which other goals the scene has
    std::mt19937_64 words(description_seed(scene.name(), goal.object->id));
    const Vec3f eye = goal.view_points.front().agent_state.position_m + Vec3f(0.0f, eye_height, 0.0f);
    const std::optional<DescriptionFacts> facts = describe(scene.info(), *goal.object, eye, &words);
    descriptions_[&goal] = facts ? description_text(*facts, &words) : "";
  }
}

const std::vector<const SceneGoal*>& GoatTargets::goals_of(const std::string& category) const {
  return by_category_.at(category);
}

const std::string& GoatTargets::description(const SceneGoal& goal) const { return descriptions_.at(&goal); }

const std::vector<ImageGoal>& GoatTargets::images(const SceneGoal& goal, std::mt19937_64* rng) {
  const auto found = images_.find(&goal);
  if (found != images_.end()) return found->second;
  const auto start = std::chrono::steady_clock::now();
  std::vector<ImageGoal> made = make_image_goals(scene_, goal, config_, sink_, renderer_.get(), rng);
  image_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  rendered_ += made.size();
  return images_[&goal] = std::move(made);
}

size_t GoatTargets::describable() const {
  size_t n = 0;
  for (const auto& [goal, text] : descriptions_) n += text.empty() ? 0 : 1;
  return n;
}

}  // namespace stegnav::dataset
