// Bad episode files: one clear error naming the file, the episode and the field.
#include <catch2/catch.hpp>

#include <fstream>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/dataset/goat_io.hpp"
#include "stegnav/dataset/text_file.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

using namespace stegnav::dataset;
using nlohmann::json;

// A small valid file in GOAT-Bench's shape: episode 4 with three tasks.
json valid_file() {
  const json view = {{"agent_state", {{"position", {1.0, 0.0, 1.0}}, {"rotation", {0, 0, 0, 1}}}}, {"iou", 0.2}};
  const json image = {{"position", {0.0, 1.2, 0.0}}, {"rotation", {0, 0, 0, 1}},     {"hfov", 80},
                      {"image_dimensions", {512, 512}}, {"frame_coverage", 0.3}, {"object_coverage", 0.8}};
  const json chair = {{"object_category", "chair"}, {"object_id", "chair_5"}, {"position", {1.0, 0.4, 2.0}},
                      {"children_object_categories", json::array()}, {"view_points", {view}},
                      {"image_goals", {image}}, {"lang_desc", "the red chair"}, {"room_name", "extra field"}};
  const json episode = {{"episode_id", 4},
                        {"scene_id", "hm3d/val//00001-abc/abc.basis.glb"},
                        {"scene_dataset_config", "x.json"},
                        {"start_position", {0.0, 0.0, 0.0}},
                        {"start_rotation", {0, 0.70711, 0, 0.70711}},
                        {"tasks", {{"chair", "object", nullptr}, {"chair", "description", "chair_5"},
                                   {"chair", "image", "chair_5", 0}}},
                        {"info", {{"unused", true}}}};
  return {{"episodes", {episode}}, {"goals", {{"abc.basis.glb_chair", {chair}}}}};
}

// The message of the error reading `file` written as <temp>/abc.json.
std::string error_of(const json& file) {
  const TempDir temp;
  const std::string path = temp.path("abc.json");
  write_text_file(path, file.dump());
  try {
    read_goat_file(path);
  } catch (const Error& e) {
    return e.what();
  }
  FAIL("no error for a bad file");
  return "";
}

}  // namespace

TEST_CASE("goat errors: the valid file loads, extra fields ignored", "[dataset]") {
  const GoatFile file = goat_from_json(valid_file(), "abc.json");
  REQUIRE(file.episodes.size() == 1);
  CHECK(file.episodes[0].tasks.size() == 3);
}

TEST_CASE("goat errors: truncated gzip names the file", "[dataset]") {
  const TempDir temp;
  const std::string path = temp.path("abc.json.gz");
  write_text_file(path, valid_file().dump());
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  }
  CHECK_THROWS_WITH(read_goat_file(path), Catch::Contains(path) && Catch::Contains("truncated gzip"));
}

TEST_CASE("goat errors: a field of the wrong JSON type", "[dataset]") {
  json file = valid_file();
  file["episodes"][0]["start_position"][1] = "abc";
  CHECK_THAT(error_of(file), Catch::Contains("abc.json: episode 4: start_position[1]: expected a number, got \"abc\""));

  file = valid_file();
  file["episodes"][0]["tasks"] = "chair";
  CHECK_THAT(error_of(file), Catch::Contains("abc.json: episode 4: tasks: expected an array"));

  file = valid_file();
  file["goals"]["abc.basis.glb_chair"][0]["view_points"][0]["iou"] = nullptr;
  CHECK_THAT(error_of(file), Catch::Contains("goals[\"abc.basis.glb_chair\"][0].view_points[0].iou: expected a number"));

  file = valid_file();
  file["episodes"][0].erase("scene_id");
  CHECK_THAT(error_of(file), Catch::Contains("abc.json: episode 4: scene_id: missing field"));
}

TEST_CASE("goat errors: an unknown task type", "[dataset]") {
  json file = valid_file();
  file["episodes"][0]["tasks"][1][1] = "sound";
  CHECK_THAT(error_of(file), Catch::Contains("abc.json: episode 4: tasks[1][1]: unknown task type \"sound\""));
}

TEST_CASE("goat errors: an object_id absent from the goals", "[dataset]") {
  json file = valid_file();
  file["episodes"][0]["tasks"][1][2] = "chair_99";
  CHECK_THAT(error_of(file), Catch::Contains("abc.json: episode 4: tasks[1][2] = \"chair_99\": no such object_id in "
                                             "goals[\"abc.basis.glb_chair\"]"));
  file = valid_file();
  file["episodes"][0]["tasks"][0][0] = "sofa";
  CHECK_THAT(error_of(file), Catch::Contains("abc.json: episode 4: tasks[0][0] = \"sofa\": no goals[\"abc.basis.glb_sofa\"]"));
}

TEST_CASE("goat errors: an image index out of range", "[dataset]") {
  json file = valid_file();
  file["episodes"][0]["tasks"][2][3] = 3;
  CHECK_THAT(error_of(file), Catch::Contains("abc.json: episode 4: tasks[2][3] = 3: out of range, \"chair_5\" has 1 "
                                             "image_goals"));
  file["episodes"][0]["tasks"][2] = {"chair", "image", "chair_5"};
  CHECK_THAT(error_of(file), Catch::Contains("abc.json: episode 4: tasks[2]: an image task needs a 4th element"));
}

}  // namespace stegnav::test
