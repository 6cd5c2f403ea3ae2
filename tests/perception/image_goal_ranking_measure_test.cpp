// Not run by default ("[.]"): the image-goal ranking figure of
// docs/perception.md ("Image-goal ranking"):
//   build/test_perception "[measure]"
// How often a generated image goal's feature ranks the true instance first
// among the same-category instances of its scene, each seen as the agent
// would keep it: the masked crop of the instance from its best view point.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <map>
#include <set>

#include "dataset/generated_scenes.hpp"
#include "stegnav/core/image_io.hpp"
#include "stegnav/dataset/camera_rotation.hpp"
#include "stegnav/dataset/goat_generator.hpp"
#include "stegnav/perception/appearance.hpp"
#include "stegnav/sim/renderer.hpp"

namespace stegnav::perception {
namespace {

using namespace stegnav::dataset;

constexpr int kHouses = 15;             // generated houses (seeds 501, 502, ...)
constexpr int kEpisodesPerHouse = 12;   // GOAT episodes drawn in each
const CameraIntrinsics kAgentCamera{256, 256, 90.0};  // the crop camera: the mapping frame size

// The tight box of `id` in `frame` and its mask cropped to it; false when
// no pixel shows it.
bool instance_crop(const sim::Frame& frame, std::uint32_t id, Box2i* box, Mask* mask) {
  Box2i b{frame.instance.width(), frame.instance.height(), 0, 0};
  for (int y = 0; y < frame.instance.height(); ++y) {
    for (int x = 0; x < frame.instance.width(); ++x) {
      if (frame.instance.at(x, y) != id) continue;
      b.x0 = std::min(b.x0, x), b.y0 = std::min(b.y0, y);
      b.x1 = std::max(b.x1, x + 1), b.y1 = std::max(b.y1, y + 1);
    }
  }
  if (b.empty()) return false;
  *mask = Mask(b.width_px(), b.height_px(), 0);
  for (int y = b.y0; y < b.y1; ++y) {
    for (int x = b.x0; x < b.x1; ++x) {
      if (frame.instance.at(x, y) == id) mask->at(x - b.x0, y - b.y0) = 255;
    }
  }
  *box = b;
  return true;
}

// What a node would hold for this instance: the masked crop from its best
// (highest-IoU) view point, camera at the sensor height turned to the box.
AppearanceFeature node_feature(const SceneGoal& goal, sim::Renderer* renderer, const SceneGoalConfig& config) {
  ViewPointConfig views = config.views;
  views.camera = kAgentCamera;
  const Camera camera = iou_camera(goal.view_points.front().agent_state.position_m, goal.visibility->box(), views);
  sim::Frame frame;
  renderer->render(camera, &frame);
  Box2i box;
  Mask mask;
  REQUIRE(instance_crop(frame, goal.object->id, &box, &mask));  // a view point sees its object
  return compute_appearance(frame.rgb, box, &mask);
}

// The share of first place the true candidate gets: 1 when it alone is the
// most similar, 1/k when k candidates tie for first with it, else 0.
double top1_credit(const std::vector<float>& similarity, size_t truth) {
  size_t above = 0, tied = 0;
  for (size_t k = 0; k < similarity.size(); ++k) {
    if (similarity[k] > similarity[truth]) ++above;
    if (similarity[k] == similarity[truth]) ++tied;
  }
  return above > 0 ? 0.0 : 1.0 / tied;
}

struct Tally {
  size_t goals = 0, contested = 0;      // goals; those with >= 2 candidates
  double hits = 0, contested_hits = 0;  // top-1 credit
  double chance = 0, contested_chance = 0;  // sum of 1 / candidates
  double true_similarity = 0, best_other = 0;  // sums over contested goals
  void add(double credit, size_t candidates, float truth, float other) {
    ++goals;
    hits += credit;
    chance += 1.0 / candidates;
    if (candidates < 2) return;
    ++contested;
    contested_hits += credit;
    contested_chance += 1.0 / candidates;
    true_similarity += truth;
    best_other += other;
  }
  void print(const char* name) const {
    std::printf("  %-36s top-1 %.3f of %zu goals (chance %.3f); with >= 2 candidates: %.3f of %zu (chance %.3f), "
                "mean similarity true %.3f, best other %.3f\n",
                name, hits / goals, goals, chance / goals, contested_hits / contested, contested,
                contested_chance / contested, true_similarity / contested, best_other / contested);
  }
};

}  // namespace

TEST_CASE("image-goal ranking of the true instance among same-category candidates", "[.][measure]") {
  const auto start = std::chrono::steady_clock::now();
  const test::GeneratedScenes& houses = test::generated_scenes(501, kHouses);
  Tally whole_image, windowed_image, boxed_reference, masked_reference;
  std::map<size_t, size_t> candidates_histogram;
  for (int h = 0; h < kHouses; ++h) {
    const GenerationScene scene(houses.folders[h], cat("val/house", h, "/x.glb"), SceneGoalConfig{});
    test::TempDir out("stegnav-ranking");
    GoatGeneratorConfig config;
    config.episodes = kEpisodesPerHouse;
    config.verify_with_oracle = false;  // only the image goals matter here
    const GoatFile file = generate_goat_file(scene, config, 900 + h, ImageSink{out.root(), "x/images"});
    const std::unique_ptr<sim::Renderer> renderer = sim::make_renderer(sim::RendererKind::embree, scene.caster());
    std::map<std::uint32_t, AppearanceFeature> node_features;  // by semantic id
    std::set<std::pair<std::string, int>> seen;                // (object id, image index)
    for (const GoatEpisode& episode : file.episodes) {
      for (size_t t = 0; t < episode.tasks.size(); ++t) {
        const Subtask& task = episode.tasks[t];
        if (task.modality != Modality::image || !seen.insert({task.object_id.str(), task.image_index}).second) continue;
        const GoalInstance& instance = *accepted_instances(file, episode, t).front();
        const ImageGoal& image_goal = instance.image_goals.at(task.image_index);
        // the reference: the goal image as the agent gets it, and (what a
        // detector, or a detector and SAM, on the goal image would give) the
        // target's box or mask in it, from the goal camera re-rendered
        const RgbImage reference = read_rgb_image(out.path(image_goal.image_path));
        Camera goal_camera;
        goal_camera.intrinsics = {image_goal.width_px, image_goal.height_px, image_goal.hfov_deg};
        goal_camera.pose = camera_pose_of(image_goal.position_m, image_goal.rotation_xyzw);
        sim::Frame goal_frame;
        renderer->render(goal_camera, &goal_frame);
        const SceneGoal* truth_goal = nullptr;
        for (const SceneGoal& g : scene.goals()) {
          if (g.id.str() == task.object_id.str()) truth_goal = &g;
        }
        REQUIRE(truth_goal != nullptr);
        Box2i goal_box;
        Mask goal_mask;
        REQUIRE(instance_crop(goal_frame, truth_goal->object->id, &goal_box, &goal_mask));
        const AppearanceFeature whole = compute_appearance(reference);
        const std::vector<AppearanceFeature> windows = window_features(reference);
        const AppearanceFeature boxed = compute_appearance(goal_frame.rgb, goal_box, nullptr);
        const AppearanceFeature masked = compute_appearance(goal_frame.rgb, goal_box, &goal_mask);
        // the candidates: every instance of the category with a view point
        const std::vector<const SceneGoal*> candidates = scene.goals_of(task.object_category);
        std::vector<float> sim_whole, sim_windowed, sim_boxed, sim_masked;
        size_t truth = candidates.size();
        for (size_t k = 0; k < candidates.size(); ++k) {
          const std::uint32_t id = candidates[k]->object->id;
          if (candidates[k] == truth_goal) truth = k;
          if (!node_features.count(id)) node_features[id] = node_feature(*candidates[k], renderer.get(), scene.config());
          sim_whole.push_back(cosine_similarity(whole, node_features[id]));
          sim_windowed.push_back(best_window_similarity(windows, node_features[id]));
          sim_boxed.push_back(cosine_similarity(boxed, node_features[id]));
          sim_masked.push_back(cosine_similarity(masked, node_features[id]));
        }
        REQUIRE(truth < candidates.size());
        ++candidates_histogram[candidates.size()];
        const auto best_other = [&](const std::vector<float>& s) {
          float best = -1.0f;
          for (size_t k = 0; k < s.size(); ++k) {
            if (k != truth) best = std::max(best, s[k]);
          }
          return best;
        };
        whole_image.add(top1_credit(sim_whole, truth), candidates.size(), sim_whole[truth], best_other(sim_whole));
        windowed_image.add(top1_credit(sim_windowed, truth), candidates.size(), sim_windowed[truth],
                           best_other(sim_windowed));
        boxed_reference.add(top1_credit(sim_boxed, truth), candidates.size(), sim_boxed[truth], best_other(sim_boxed));
        masked_reference.add(top1_credit(sim_masked, truth), candidates.size(), sim_masked[truth],
                             best_other(sim_masked));
      }
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("image-goal ranking, pixel features (%d houses from seed 501, %d episodes each, %.0f s):\n", kHouses,
              kEpisodesPerHouse, seconds);
  whole_image.print("reference = whole goal image:");
  windowed_image.print("reference = best window of it:");
  boxed_reference.print("reference = target's box in it:");
  masked_reference.print("reference = target's mask in it:");
  std::printf("  candidates per goal:");
  for (const auto& [count, goals] : candidates_histogram) std::printf(" %zu: %zu goals;", count, goals);
  std::printf("\n");
  REQUIRE(whole_image.contested > 0);
}

}  // namespace stegnav::perception
