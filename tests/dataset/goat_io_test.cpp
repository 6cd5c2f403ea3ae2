// Reading the real GOAT-Bench files, and write -> read round trips.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "dataset/reference_files.hpp"
#include "stegnav/dataset/goat_io.hpp"
#include "stegnav/dataset/text_file.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

using namespace stegnav::dataset;

size_t subtask_count(const GoatFile& file) {
  size_t n = 0;
  for (const GoatEpisode& episode : file.episodes) n += episode.tasks.size();
  return n;
}

void check_same(const GoatFile& a, const GoatFile& b) {
  REQUIRE(a.episodes.size() == b.episodes.size());
  for (size_t e = 0; e < a.episodes.size(); ++e) {
    const GoatEpisode &x = a.episodes[e], &y = b.episodes[e];
    CHECK(x.episode_id == y.episode_id);
    CHECK(x.scene_id == y.scene_id);
    CHECK(x.scene_dataset_config == y.scene_dataset_config);
    CHECK((x.start.position_m - y.start.position_m).norm() < 1e-4f);
    REQUIRE(x.tasks.size() == y.tasks.size());
    for (size_t t = 0; t < x.tasks.size(); ++t) {
      CHECK(x.tasks[t].object_category == y.tasks[t].object_category);
      CHECK(x.tasks[t].modality == y.tasks[t].modality);
      CHECK(x.tasks[t].object_id == y.tasks[t].object_id);
      CHECK(x.tasks[t].image_index == y.tasks[t].image_index);
    }
  }
  REQUIRE(a.goals.size() == b.goals.size());
  for (const auto& [key, instances] : a.goals) {
    REQUIRE(b.goals.count(key) == 1);
    const std::vector<GoalInstance>& other = b.goals.at(key);
    REQUIRE(instances.size() == other.size());
    for (size_t i = 0; i < instances.size(); ++i) {
      CHECK(instances[i].object_id == other[i].object_id);
      CHECK(instances[i].lang_desc == other[i].lang_desc);
      CHECK(instances[i].view_points.size() == other[i].view_points.size());
      REQUIRE(instances[i].image_goals.size() == other[i].image_goals.size());
      for (size_t k = 0; k < instances[i].image_goals.size(); ++k) {
        CHECK(instances[i].image_goals[k].hfov_deg == other[i].image_goals[k].hfov_deg);
        CHECK(instances[i].image_goals[k].image_path == other[i].image_goals[k].image_path);
      }
    }
  }
}

}  // namespace

TEST_CASE("goat io: the two real val_unseen files load with their counts", "[dataset]") {
  const std::string dir = reference_split_dir();
  if (dir.empty()) return;
  const GoatFile tee = read_goat_file(dir + "/content/TEEsavR23oF.json.gz");
  const GoatFile dye = read_goat_file(dir + "/content/DYehNKdT76V.json.gz");
  CHECK(tee.episodes.size() == 10);
  CHECK(dye.episodes.size() == 10);
  CHECK(subtask_count(tee) == 73);
  CHECK(subtask_count(dye) == 76);

  // the first episode of TEEsavR23oF, as the file has it
  const GoatEpisode& first = tee.episodes.front();
  CHECK(first.episode_id.str() == "0");
  CHECK(first.scene_id == "hm3d/val//00800-TEEsavR23oF/TEEsavR23oF.basis.glb");
  CHECK(first.start.position_m.x() == Approx(-2.82445));
  CHECK(first.start.rotation_xyzw[1] == Approx(0.68746));
  REQUIRE(first.tasks.size() == 5);
  CHECK(first.tasks[0].modality == Modality::description);
  CHECK(first.tasks[0].object_id.str() == "pillow_608");
  CHECK(first.tasks[3].modality == Modality::object);
  CHECK(first.tasks[3].object_id.empty());

  // semantics: a description accepts one instance, an object task the category
  CHECK(accepted_instances(tee, first, 0).size() == 1);
  CHECK(accepted_instances(tee, first, 4).size() == tee.goals.at("TEEsavR23oF.basis.glb_pillow").size());
  const GoalInstance& refrigerator = tee.goals.at("TEEsavR23oF.basis.glb_refrigerator").front();
  CHECK(refrigerator.lang_desc.find("next to the kitchen cabinet and the worktop") != std::string::npos);
  CHECK(refrigerator.view_points.size() == 36);
  // an object_id's name part need not be its category
  CHECK(dye.goals.at("DYehNKdT76V.basis.glb_picture").front().object_id.str() == "painting_3");
}

TEST_CASE("goat io: real files survive write -> read, and writing is stable", "[dataset]") {
  const std::string dir = reference_split_dir();
  if (dir.empty()) return;
  const TempDir temp;
  for (const char* scene : {"TEEsavR23oF", "DYehNKdT76V"}) {
    const GoatFile original = read_goat_file(dir + "/content/" + scene + ".json.gz");
    const std::string path = temp.path(std::string(scene) + ".json.gz");
    write_goat_file(path, original);
    const GoatFile again = read_goat_file(path);
    check_same(original, again);
    // a second cycle writes the same bytes
    const std::string plain = temp.path(std::string(scene) + ".json");
    write_goat_file(plain, again);
    write_goat_file(temp.path("twice.json"), read_goat_file(plain));
    CHECK(read_text_file(plain) == read_text_file(temp.path("twice.json")));
  }
}

TEST_CASE("goat io: an episode file built in memory round-trips, image paths included", "[dataset]") {
  GoatFile file;
  GoalInstance chair;
  chair.object_category = "chair";
  chair.object_id = goal_object_id("chair", 12);
  chair.position_m = Vec3f(1.0f, 0.5f, -2.0f);
  chair.lang_desc = "the red chair in the kitchen";
  chair.view_points.push_back({{Vec3f(1.0f, 0.0f, -1.0f), kIdentityXyzw}, 0.75});
  ImageGoal image;
  image.hfov_deg = 75.0;
  image.image_path = "00001-abc/images/chair_12_0.png";
  chair.image_goals.push_back(image);
  file.goals["abc.glb_chair"].push_back(chair);
  GoatEpisode episode;
  episode.episode_id = EpisodeId("ep-7");
  episode.scene_id = "val/00001-abc/abc.glb";
  episode.tasks = {{"chair", Modality::object, {}, -1},
                   {"chair", Modality::description, chair.object_id, -1},
                   {"chair", Modality::image, chair.object_id, 0}};
  file.episodes.push_back(episode);
  validate_goat_file(file);

  const TempDir temp;
  write_goat_file(temp.path("abc.json.gz"), file);
  const GoatFile again = read_goat_file(temp.path("abc.json.gz"));
  check_same(file, again);
  CHECK(again.episodes[0].episode_id.str() == "ep-7");
  CHECK(semantic_id_of(again.episodes[0].tasks[1].object_id) == 12u);
  CHECK(accepted_instances(again, again.episodes[0], 2).front()->image_goals[0].image_path ==
        "00001-abc/images/chair_12_0.png");
}

}  // namespace stegnav::test
