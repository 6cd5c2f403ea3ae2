// `stegnav dataset stats`, `stegnav dataset compare` and `stegnav gen-episodes` as a user runs them.
#include <catch2/catch.hpp>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "stegnav/scene/hm3d_writer.hpp"
#include "stegnav/scene/house_generator.hpp"
#include "support/eval_runs.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

nlohmann::json stats_json(const std::string& path) {
  const CommandResult result = run_stegnav("dataset stats " + shell_quote(path) + " --json");
  INFO(result.stderr_text);
  REQUIRE(result.exit_code == 0);
  return nlohmann::json::parse(result.stdout_text);
}

}  // namespace

TEST_CASE("dataset cli: stats --json on the real val_unseen files", "[cli]") {
  const std::string split = source_dir() + "/../shared/reference/goat_bench/val_unseen";
  if (!std::filesystem::is_directory(split + "/content")) {
    WARN("GOAT-Bench reference files absent (" << split << "/content): test skipped");
    return;
  }
  const nlohmann::json stats = stats_json(split);
  CHECK(stats.at("scenes") == 2);
  CHECK(stats.at("episodes") == 20);
  CHECK(stats.at("subtasks") == 149);
  CHECK(stats.at("per_modality").at("object") == 51);
  CHECK(stats.at("per_modality").at("description") == 55);
  CHECK(stats.at("per_modality").at("image") == 43);
  CHECK(stats.at("subtasks_per_episode").at("min") == 5);
  CHECK(stats.at("subtasks_per_episode").at("max") == 10);
  // one file alone
  const nlohmann::json one = stats_json(split + "/content/TEEsavR23oF.json.gz");
  CHECK(one.at("episodes") == 10);
  CHECK(one.at("subtasks") == 73);
}

TEST_CASE("dataset cli: compare the real val_unseen files with a generated split, its scenes read", "[cli]") {
  const std::string real = source_dir() + "/../shared/reference/goat_bench/val_unseen";
  if (!std::filesystem::is_directory(real + "/content")) {
    WARN("GOAT-Bench reference files absent (" << real << "/content): test skipped");
    return;
  }
  const TempDir dir;
  make_tiny_split(dir.root());
  const CommandResult result = run_stegnav("dataset compare " + shell_quote(real) + " " + shell_quote(dir.path("episodes")) +
                                           " --json --scenes - --scenes " + shell_quote(dir.path("scenes")));
  INFO(result.stderr_text);
  REQUIRE(result.exit_code == 0);
  const nlohmann::json both = nlohmann::json::parse(result.stdout_text);
  const nlohmann::json& r = both.at("real");
  // the real files' figures (also /work/notes-style counts in docs/datasets.md)
  CHECK(r.at("subtasks") == 149);
  CHECK(r.at("episodes") == 20);
  CHECK(r.at("modality_share").at("object").get<double>() == Approx(51.0 / 149));
  CHECK(r.at("instance_subtasks") == 98);
  CHECK(r.at("distractor_share").get<double>() == Approx(21.0 / 98));  // 16 description + 5 image, all in TEEsavR23oF
  CHECK(r.at("storeys_per_scene").at("median") == 2.0);
  CHECK(r.at("multi_storey_scene_share") == 1.0);
  CHECK(r.at("one_storey_episode_share") == 1.0);
  CHECK(r.at("view_points_per_instance").at("median") == 10.0);
  CHECK(r.at("image_frame_coverage").at("n") == 43);
  CHECK_FALSE(r.contains("scene_facts"));
  // the generated split, its scenes read: objects, rooms, navmesh, geodesics
  const nlohmann::json& s = both.at("synth");
  REQUIRE(s.contains("scene_facts"));
  CHECK(s.at("scene_facts").at("objects_per_scene").at("median").get<double>() > 10);
  CHECK(s.at("scene_facts").at("rooms_per_scene").at("median").get<double>() >= 2);
  CHECK(s.at("scene_facts").at("navigable_area_m2").at("median").get<double>() > 10);
  CHECK(s.at("scene_facts").at("start_goal_geodesic_m").at("n").get<int>() == s.at("episodes").get<int>());
  CHECK(s.at("scene_facts").at("start_goal_geodesic_m").at("median").get<double>() >=
        s.at("start_goal_euclidean_m").at("median").get<double>() - 1e-6);
  // the table
  const CommandResult table = run_stegnav("dataset compare " + shell_quote(real) + " " + shell_quote(dir.path("episodes")));
  REQUIRE(table.exit_code == 0);
  CHECK(table.stdout_text.find("| description and image subtasks with >= 2 same-category instances | 21.4 % |") !=
        std::string::npos);
  // bad input: an ObjectNav or empty split, too many --scenes
  CHECK(run_stegnav("dataset compare " + shell_quote(real)).exit_code == 1);
  const CommandResult three = run_stegnav("dataset compare " + shell_quote(real) + " " + shell_quote(real) +
                                          " --scenes a --scenes b --scenes c");
  CHECK(three.exit_code == 1);
  CHECK(three.stderr_text.find("--scenes: at most two") != std::string::npos);
  // every field of the real files is modelled: nothing reported
  CHECK(r.at("unmodelled_fields").empty());
  CHECK(result.stderr_text.find("fields not modelled") == std::string::npos);
}

TEST_CASE("dataset cli: compare reports the fields a split has that the reader does not model", "[cli]") {
  const std::string real = source_dir() + "/../shared/reference/goat_bench/val_unseen";
  if (!std::filesystem::is_directory(real + "/content")) {
    WARN("GOAT-Bench reference files absent (" << real << "/content): test skipped");
    return;
  }
  const TempDir dir;
  std::string name;
  for (const auto& entry : std::filesystem::directory_iterator(real + "/content")) {
    if (entry.path().extension() == ".gz") name = entry.path().filename().string();
  }
  REQUIRE(!name.empty());
  const CommandResult unzipped = run_command("gzip -dc " + shell_quote(real + "/content/" + name));
  REQUIRE(unzipped.exit_code == 0);
  nlohmann::json file = nlohmann::json::parse(unzipped.stdout_text);
  // fields a newer release might add
  file["info"] = {{"version", 2}};
  for (nlohmann::json& episode : file.at("episodes")) episode["difficulty"] = "hard";
  size_t instances = 0;
  for (auto& [key, list] : file.at("goals").items()) {
    for (nlohmann::json& instance : list) {
      instance["object_name"] = "x";
      ++instances;
      if (!instance.at("view_points").empty()) instance.at("view_points")[0].at("agent_state")["sensor"] = 1;
    }
  }
  std::filesystem::create_directories(dir.path("split/content"));
  write_text(dir.path("split/content/extra.json"), file.dump());
  const CommandResult result =
      run_stegnav("dataset compare " + shell_quote(dir.path("split")) + " " + shell_quote(real) + " --json");
  INFO(result.stderr_text);
  REQUIRE(result.exit_code == 0);  // reported, not fatal
  const nlohmann::json fields = nlohmann::json::parse(result.stdout_text).at("real").at("unmodelled_fields");
  CHECK(fields.at("info") == 1);
  CHECK(fields.at("episodes[].difficulty") == file.at("episodes").size());
  CHECK(fields.at("goals.*[].object_name") == instances);
  CHECK(fields.at("goals.*[].view_points[].agent_state.sensor").get<size_t>() >= 1);
  CHECK(result.stderr_text.find("warning: dataset compare: ") != std::string::npos);
  CHECK(result.stderr_text.find("fields not modelled, ignored: episodes[].difficulty (") != std::string::npos);
}

TEST_CASE("dataset cli: a bad path is one clear error", "[cli]") {
  const TempDir dir;
  const CommandResult result = run_stegnav("dataset stats " + shell_quote(dir.root()));
  CHECK(result.exit_code == 1);
  CHECK_THAT(result.stderr_text, Catch::Contains("not a split folder (no content/ inside"));
  CHECK(run_stegnav("dataset frobnicate x").exit_code == 1);
}

TEST_CASE("dataset cli: gen-episodes on a tiny generated house, then stats", "[cli]") {
  const TempDir dir;
  scene::GeneratorConfig config;
  config.plan.min_rooms = 3;
  config.plan.max_rooms = 3;
  config.plan.max_area_m2 = 60;
  const scene::GeneratedHouse house = scene::generate_house(5, config, scene::make_generator_catalog(config));
  scene::write_hm3d_scene(dir.root(), "val", house.name, house.house, house.info);
  const std::string name = house.name.substr(house.name.find('-') + 1);

  for (const char* kind : {"goat", "objectnav"}) {
    const std::string out = dir.path(std::string("episodes-") + kind);
    const CommandResult result = run_stegnav("gen-episodes --scenes " + shell_quote(dir.path("scenes/val")) + " --out " +
                                         shell_quote(out) + " --kind " + kind + " --episodes-per-scene 3 --seed 9");
    INFO(result.stderr_text);
    REQUIRE(result.exit_code == 0);
    CHECK(std::filesystem::is_regular_file(out + "/content/" + name + ".json.gz"));
    CHECK(std::filesystem::is_regular_file(out + "/generation.json"));
    const nlohmann::json stats = stats_json(out);
    CHECK(stats.at("format") == kind);
    CHECK(stats.at("scenes") == 1);
    CHECK(stats.at("episodes") == 3);
    if (std::string(kind) == "goat") {
      CHECK(stats.at("subtasks").get<int>() >= 15);
      CHECK(stats.at("subtasks_per_episode").at("max").get<int>() <= 10);
    }
  }
  const CommandResult bad = run_stegnav("gen-episodes --scenes " + shell_quote(dir.root()) + " --out " +
                                    shell_quote(dir.path("x")) + " --kind goat --episodes-per-scene 3 --seed 1");
  CHECK(bad.exit_code == 1);
  CHECK_THAT(bad.stderr_text, Catch::Contains("no scene folders"));
  CHECK(run_stegnav("gen-episodes --scenes x --out y --kind pointnav --episodes-per-scene 3 --seed 1").exit_code == 1);
}

}  // namespace stegnav::test
