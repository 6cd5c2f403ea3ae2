// GOAT-Bench episodes on generated houses: shape, mix, goals, images, oracle.
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>

#include <nlohmann/json.hpp>

#include "dataset/generated_scenes.hpp"
#include "stegnav/core/image_io.hpp"
#include "stegnav/dataset/goat_generator.hpp"
#include "stegnav/dataset/goat_io.hpp"
#include "stegnav/dataset/oracle.hpp"

namespace stegnav::test {
namespace {

using namespace stegnav::dataset;

struct GoatFixture {
  TempDir out{"stegnav-goat"};
  std::unique_ptr<GenerationScene> scene;
  GoatFile file;
  GoatGenerationReport report;
};

// One house, 8 episodes, generated once per run.
const GoatFixture& goat_fixture() {
  static std::unique_ptr<GoatFixture> fixture;
  if (fixture) return *fixture;
  fixture = std::make_unique<GoatFixture>();
  const GeneratedScenes& scenes = generated_scenes(11, 1);
  fixture->scene = std::make_unique<GenerationScene>(scenes.folders[0], "val/scene/x.glb", SceneGoalConfig{});
  GoatGeneratorConfig config;
  config.episodes = 8;
  const ImageSink sink{fixture->out.root(), "x/images"};
  fixture->file = generate_goat_file(*fixture->scene, config, 7, sink, &fixture->report);
  return *fixture;
}

}  // namespace

// The failing subtasks, one a line, for messages.
std::string failures(const std::vector<SubtaskRecord>& records, const SuccessProtocol& protocol) {
  std::string text;
  for (const SubtaskRecord& r : records) {
    if (score_subtask(r, protocol).success) continue;
    text += cat("\n  episode ", r.episode_id.str(), " subtask ", r.subtask_index, ": d0 ", r.d0_m, " m, walked ",
                r.path_length_m, " m, stopped ", r.stop_distance_m, " m away after ", r.steps, " steps",
                r.called_stop ? "" : " (no stop)");
  }
  return text;
}

TEST_CASE("goat generator: episodes of 5 to 10 subtasks with repeated targets", "[dataset]") {
  const GoatFixture& f = goat_fixture();
  REQUIRE(f.file.episodes.size() == 8);
  std::map<Modality, size_t> modality;
  size_t subtasks = 0;
  for (const GoatEpisode& episode : f.file.episodes) {
    CHECK(episode.tasks.size() >= 5);
    CHECK(episode.tasks.size() <= 10);
    std::set<std::string> categories;
    for (const Subtask& task : episode.tasks) {
      categories.insert(task.object_category);
      ++modality[task.modality];
      ++subtasks;
    }
    CHECK(categories.size() < episode.tasks.size());  // some target comes back
    // the start stands on the scene's island
    sim::NavMeshQuery query(f.scene->navmesh());
    CHECK(query.is_navigable(episode.start.position_m));
    CHECK(query.island_of(episode.start.position_m) == f.scene->island());
  }
  // every modality is used, none dominates (the real split: 37 / 32 / 31 %)
  for (Modality m : kModalities) {
    INFO(to_string(m) << ": " << modality[m] << " of " << subtasks);
    CHECK(modality[m] >= subtasks / 6);
  }
}

TEST_CASE("goat generator: view points near the object, with their IoU", "[dataset]") {
  const GoatFixture& f = goat_fixture();
  for (const auto& [key, instances] : f.file.goals) {
    for (const GoalInstance& instance : instances) {
      sim::NavMeshQuery query(f.scene->navmesh());
      REQUIRE_FALSE(instance.view_points.empty());
      const SceneGoal* goal = f.scene->goal_of_object(*semantic_id_of(instance.object_id));
      REQUIRE(goal != nullptr);
      const Box3f& box = goal->visibility->box();
      for (const ViewPoint& view : instance.view_points) {
        const Vec3f& p = view.agent_state.position_m;
        CHECK(view.iou >= 0.1);
        CHECK(view.iou <= 1.0);
        const float dx = std::max({0.0f, box.min_m.x() - p.x(), p.x() - box.max_m.x()});
        const float dz = std::max({0.0f, box.min_m.z() - p.z(), p.z() - box.max_m.z()});
        CHECK(std::hypot(dx, dz) <= 1.0f + 1e-4f);
        CHECK(query.is_navigable(p));
        CHECK(query.island_of(p) == f.scene->island());
        // on the 0.25 m lattice centred on the object
        const float gx = (p.x() - box.center_m().x()) / 0.25f;
        CHECK(std::abs(gx - std::round(gx)) < 1e-3f);
      }
    }
  }
}

TEST_CASE("goat generator: image goals are rendered PNGs that show the instance", "[dataset]") {
  const GoatFixture& f = goat_fixture();
  size_t images = 0;
  for (const auto& [key, instances] : f.file.goals) {
    for (const GoalInstance& instance : instances) {
      for (const ImageGoal& image : instance.image_goals) {
        ++images;
        CHECK(image.hfov_deg >= 60.0);
        CHECK(image.hfov_deg <= 120.0);
        CHECK(image.width_px == 512);
        CHECK(image.object_coverage >= 0.7);
        CHECK(image.frame_coverage > 0.0);
        REQUIRE(image.image_path.rfind("x/images/", 0) == 0);
        const RgbImage png = read_rgb_image(f.out.path(image.image_path));
        CHECK(png.width() == 512);
        CHECK(png.height() == 512);
      }
    }
  }
  CHECK(images == f.report.images);
  CHECK(images > 0);
}

TEST_CASE("goat generator: the file round-trips and the same seed gives the same episodes", "[dataset]") {
  const GoatFixture& f = goat_fixture();
  const TempDir temp;
  write_goat_file(temp.path("x.json.gz"), f.file);
  const GoatFile again = read_goat_file(temp.path("x.json.gz"));
  CHECK(goat_to_json(again) == goat_to_json(f.file));
  REQUIRE(again.episodes.size() == f.file.episodes.size());

  GoatGeneratorConfig config;
  config.episodes = 8;
  const GoatFile same = generate_goat_file(*f.scene, config, 7, {temp.root(), "x/images"});
  CHECK(goat_to_json(same) == goat_to_json(f.file));
}

TEST_CASE("goat generator: the geodesic oracle succeeds with SPL near 1", "[dataset]") {
  const GoatFixture& f = goat_fixture();
  std::vector<SubtaskRecord> records;
  sim::NavMeshQuery navmesh(f.scene->navmesh());
  for (const GoatEpisode& episode : f.file.episodes) {
    for (const SubtaskRecord& r : run_oracle(f.file, episode, &navmesh, OracleConfig{})) records.push_back(r);
  }
  for (const char* name : {"paper", "goat-official"}) {
    const MetricsSummary summary = summarise(records, success_protocol(name));
    INFO(name << ": " << to_json(summary).dump() << failures(records, success_protocol(name)));
    CHECK(summary.subtask_mean.success_rate == 1.0);
    CHECK(summary.subtask_mean.spl > 0.95);
    CHECK(summary.episode_mean.success_rate == 1.0);
  }
}

}  // namespace stegnav::test
