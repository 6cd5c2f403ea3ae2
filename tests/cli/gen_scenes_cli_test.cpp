// `stegnav gen-scenes` and `stegnav scene-sheet` run as a user would run them.
#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "stegnav/core/image_io.hpp"
#include "stegnav/core/json_fields.hpp"
#include "support/eval_runs.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

namespace fs = std::filesystem;

size_t count_lines(const std::string& text) { return static_cast<size_t>(std::count(text.begin(), text.end(), '\n')); }

}  // namespace

TEST_CASE("gen-scenes cli: two houses in HM3D's layout, with progress and a summary", "[cli][house]") {
  const TempDir dir;
  const CommandResult result =
      run_stegnav("gen-scenes --out " + shell_quote(dir.root()) + " --count 2 --seed 0 --min-rooms 3 --max-rooms 4 --storeys 1");
  INFO(result.stderr_text);
  REQUIRE(result.exit_code == 0);
  CHECK(result.stderr_text.find("gen-scenes: 1/2 ") != std::string::npos);
  CHECK(result.stderr_text.find("gen-scenes: 2/2 ") != std::string::npos);
  CHECK(result.stderr_text.find("scenes/s, ETA") != std::string::npos);
  CHECK(result.stdout_text.find("generated 2 scenes in ") == 0);

  const nlohmann::json summary = read_json_file(dir.path("scenes/val/generation.json"));
  CHECK(summary.at("scenes") == 2);
  REQUIRE(summary.at("per_scene").size() == 2);
  int attempts = 0;
  for (const nlohmann::json& scene : summary.at("per_scene")) {
    const std::string name = scene.at("scene");
    REQUIRE(name.size() == 14);
    const std::string folder = dir.path("scenes/val/" + name);
    const std::string stem = folder + "/" + name.substr(6);
    for (const char* suffix : {".glb", ".semantic.glb", ".semantic.txt", ".scene_info.json"}) {
      INFO(stem << suffix);
      CHECK(fs::is_regular_file(stem + suffix));
    }
    CHECK(scene.at("rooms").get<int>() >= 3);
    CHECK(scene.at("rooms").get<int>() <= 4);
    attempts += scene.at("attempts").get<int>();
  }
  CHECK(summary.at("attempts") == attempts);
  CHECK(summary.at("models_failed").empty());
  CHECK(summary.at("per_scene")[0].at("scene").get<std::string>().substr(0, 6) == "00000-");
  CHECK(summary.at("per_scene")[1].at("scene").get<std::string>().substr(0, 6) == "00001-");

  // a contact sheet of the first
  const std::string folder = dir.path("scenes/val/" + summary.at("per_scene")[0].at("scene").get<std::string>());
  const CommandResult sheet =
      run_stegnav("scene-sheet " + shell_quote(folder) + " --out " + shell_quote(dir.path("sheet.png")) + " --views 2");
  INFO(sheet.stderr_text);
  REQUIRE(sheet.exit_code == 0);
  const RgbImage image = read_rgb_image(dir.path("sheet.png"));
  CHECK(image.width() >= 400);
  CHECK(image.height() >= 2 * 300);
}

TEST_CASE("gen-scenes cli: Sweet Home 3D models asked for but not fetched", "[cli][house]") {
  const TempDir dir;
  const TempDir assets("stegnav-empty-assets");
  for (const char* catalog : {"sh3d", "both"}) {
    const CommandResult result = run_stegnav("gen-scenes --out " + shell_quote(dir.root()) + " --count 1 --seed 0 --catalog " +
                                         catalog + " --assets " + shell_quote(assets.root()));
    INFO(result.stderr_text);
    CHECK(result.exit_code == 1);
    CHECK(count_lines(result.stderr_text) == 1);
    CHECK(result.stderr_text.find("stegnav gen-scenes: error: " + assets.root()) == 0);
    CHECK(result.stderr_text.find("run scripts/fetch-assets.sh") != std::string::npos);
    CHECK_FALSE(fs::exists(dir.path("scenes")));
  }
}

TEST_CASE("gen-scenes cli: bad options are one line naming the option", "[cli][house]") {
  const TempDir dir;
  const std::string out = " --out " + shell_quote(dir.root());
  const CommandResult no_count = run_stegnav("gen-scenes" + out + " --seed 1");
  CHECK(no_count.exit_code == 1);
  CHECK(no_count.stderr_text.find("--count = 0: must be >= 1") != std::string::npos);
  const CommandResult bad_seed = run_stegnav("gen-scenes" + out + " --count 1 --seed -3");
  CHECK(bad_seed.exit_code == 1);
  CHECK(bad_seed.stderr_text.find("--seed = '-3'") != std::string::npos);
  const CommandResult bad_catalog = run_stegnav("gen-scenes" + out + " --count 1 --seed 1 --catalog ikea");
  CHECK(bad_catalog.exit_code == 1);
  CHECK(bad_catalog.stderr_text.find("ikea") != std::string::npos);
  const CommandResult bad_rooms = run_stegnav("gen-scenes" + out + " --count 1 --seed 1 --min-rooms 5 --max-rooms 4");
  CHECK(bad_rooms.exit_code == 1);
  CHECK(bad_rooms.stderr_text.find("rooms = [5, 4]") != std::string::npos);
  const CommandResult bad_storeys = run_stegnav("gen-scenes" + out + " --count 1 --seed 1 --storeys 4");
  CHECK(bad_storeys.exit_code == 1);
  CHECK(bad_storeys.stderr_text.find("--storeys = 4: must be 1, 2 or 3") != std::string::npos);
  const CommandResult help = run_stegnav("gen-scenes --help");
  CHECK(help.exit_code == 0);
  CHECK(help.stdout_text.find("usage: stegnav gen-scenes") == 0);
  CHECK(run_stegnav("scene-sheet --help").stdout_text.find("usage: stegnav scene-sheet") == 0);
  const CommandResult no_scene = run_stegnav("scene-sheet " + shell_quote(dir.root()) + " --out " + shell_quote(dir.path("a.png")));
  CHECK(no_scene.exit_code == 1);
  CHECK(no_scene.stderr_text.find("expected one <name>.scene_info.json") != std::string::npos);
}

TEST_CASE("gen-scenes cli: a house with no valid layout is skipped, counted, and the run goes on", "[cli][house]") {
  const TempDir dir;
  // one attempt a house: some of these seeds need more
  const CommandResult result =
      run_stegnav("gen-scenes --out " + shell_quote(dir.root()) + " --count 6 --seed 5 --max-attempts 1");
  INFO(result.stderr_text);
  REQUIRE(result.exit_code == 0);
  const nlohmann::json summary = read_json_file(dir.path("scenes/val/generation.json"));
  const size_t skipped = summary.at("skipped").size();
  CHECK(skipped >= 1);
  CHECK(summary.at("scenes").get<size_t>() + skipped == 6);
  CHECK(summary.at("per_scene").size() == summary.at("scenes").get<size_t>());
  for (const nlohmann::json& s : summary.at("skipped")) {
    CHECK(s.at("error").get<std::string>().find("no valid layout in 1 attempts") != std::string::npos);
    CHECK(result.stderr_text.find("skipped: house " + std::to_string(s.at("seed").get<int>())) != std::string::npos);
    CHECK_FALSE(fs::exists(dir.path("scenes/val/" + s.at("scene").get<std::string>())));
  }
  CHECK(result.stdout_text.find(std::to_string(skipped) + " skipped") != std::string::npos);
  int storeys = 0;
  for (const auto& [count, houses] : summary.at("storeys").items()) storeys += houses.get<int>();
  CHECK(storeys == summary.at("scenes").get<int>());
}

}  // namespace stegnav::test
