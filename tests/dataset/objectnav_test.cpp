// ObjectNav (HM3D) episodes: file round trip, generation on generated houses.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "dataset/generated_scenes.hpp"
#include "stegnav/dataset/objectnav_generator.hpp"
#include "stegnav/dataset/oracle.hpp"
#include "stegnav/dataset/text_file.hpp"
#include "stegnav/sim/navmesh.hpp"

namespace stegnav::test {

using namespace stegnav::dataset;

TEST_CASE("objectnav: habitat-lab's fields round-trip", "[dataset]") {
  ObjectNavFile file;
  ObjectNavGoal bed{339, "bed_339", "bed", Vec3f(1, 0.5f, 2), {{{Vec3f(1, 0, 1), kIdentityXyzw}, 0.4}}};
  file.goals_by_category["abc.basis.glb_bed"] = {bed};
  ObjectNavEpisode episode;
  episode.episode_id = EpisodeId("0");
  episode.scene_id = "hm3d/val/00001-abc/abc.basis.glb";
  episode.object_category = "bed";
  episode.geodesic_distance_m = 6.5;
  file.episodes.push_back(episode);
  const TempDir temp;
  write_objectnav_file(temp.path("abc.json.gz"), file);
  const nlohmann::json json = read_json_text_file(temp.path("abc.json.gz"));
  CHECK(json.at("episodes")[0].at("info").at("geodesic_distance") == 6.5);
  CHECK(json.at("episodes")[0].at("episode_id") == "0");
  CHECK(json.at("goals_by_category").at("abc.basis.glb_bed")[0].at("object_id") == 339);
  CHECK(json.at("category_to_task_category_id").size() == 6);
  const ObjectNavFile again = read_objectnav_file(temp.path("abc.json.gz"));
  REQUIRE(again.episodes.size() == 1);
  CHECK(again.episodes[0].object_category == "bed");
  CHECK(episode_goals(again, again.episodes[0]).front().view_points.size() == 1);

  nlohmann::json bad = json;
  bad["episodes"][0]["object_category"] = "toilet";
  CHECK_THROWS_WITH(objectnav_from_json(bad, "abc.json"),
                    Catch::Contains("abc.json: episode 0: object_category = \"toilet\": no goals_by_category"));
  bad = json;
  bad["episodes"][0]["info"]["geodesic_distance"] = "far";
  CHECK_THROWS_WITH(objectnav_from_json(bad, "abc.json"),
                    Catch::Contains("abc.json: episode 0: info.geodesic_distance: expected a number"));
}

TEST_CASE("objectnav: generated episodes are balanced, their geodesic recorded, the oracle succeeds", "[dataset]") {
  const GeneratedScenes& scenes = generated_scenes(11, 1);
  const GenerationScene scene(scenes.folders[0], "val/scene/x.glb", SceneGoalConfig{});
  std::map<std::string, size_t> counts;
  ObjectNavGeneratorConfig config;
  config.episodes = 12;
  const ObjectNavFile file = generate_objectnav_file(scene, config, 3, &counts);
  REQUIRE(file.episodes.size() == 12);
  // balanced: the categories present differ by at most one episode
  size_t low = 1000, high = 0;
  for (const auto& [category, n] : counts) {
    low = std::min(low, n);
    high = std::max(high, n);
    // a structured binding cannot be captured in C++17: capture a reference to it
    const std::string& name = category;
    CHECK(std::find_if(kObjectNavCategories.begin(), kObjectNavCategories.end(),
                       [&name](const char* c) { return name == c; }) != kObjectNavCategories.end());
  }
  CHECK(high - low <= 1);
  sim::NavMeshQuery planner(scene.navmesh());
  std::vector<SubtaskRecord> records;
  for (const ObjectNavEpisode& episode : file.episodes) {
    std::vector<Vec3f> points;
    for (const ObjectNavGoal& goal : episode_goals(file, episode)) {
      for (const ViewPoint& view : goal.view_points) points.push_back(view.agent_state.position_m);
    }
    CHECK(planner.distance_to_nearest(episode.start.position_m, points).value() ==
          Approx(episode.geodesic_distance_m).margin(1e-3));
    CHECK(episode.geodesic_distance_m >= 1.0);
    for (const SubtaskRecord& r : run_oracle(file, episode, &planner, OracleConfig{})) records.push_back(r);
  }
  const MetricsSummary summary = summarise(records, success_protocol("goat-official"));
  std::string failed;
  for (const SubtaskRecord& r : records) {
    if (!score_subtask(r, success_protocol("goat-official")).success) {
      failed += cat("\n  episode ", r.episode_id.str(), ": d0 ", r.d0_m, " m, walked ", r.path_length_m,
                    " m, stopped ", r.stop_distance_m, " m away after ", r.steps, " steps");
    }
  }
  INFO(to_json(summary).dump() << failed);
  CHECK(summary.subtask_mean.success_rate == 1.0);
  CHECK(summary.subtask_mean.spl > 0.95);
}

}  // namespace stegnav::test
