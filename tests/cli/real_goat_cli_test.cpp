// The real GOAT-Bench val_unseen files run as they are: on stand-in scenes
// the test writes where the real ones would lie (a floor under the starts and
// view points of the start's storey, a small box at each goal instance with
// its semantic id and category), `stegnav eval --agent oracle` runs every
// subtask, image goals included (GOAT-Bench's files hold only their cameras:
// the goal image is rendered from the pose).
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "support/eval_runs.hpp"
#include "support/mesh_builders.hpp"
#include "support/run_command.hpp"
#include "support/scene_files.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kReferenceScenes[] = {"TEEsavR23oF", "DYehNKdT76V"};

nlohmann::json read_gz_json(const std::string& path) {
  const CommandResult unzipped = run_command("gzip -dc " + shell_quote(path));
  REQUIRE(unzipped.exit_code == 0);
  return nlohmann::json::parse(unzipped.stdout_text);
}

Vec3f vec(const nlohmann::json& j) { return Vec3f(j[0].get<float>(), j[1].get<float>(), j[2].get<float>()); }

// "microwave_238" -> 238
std::uint32_t semantic_id(const std::string& object_id) {
  return static_cast<std::uint32_t>(std::stoul(object_id.substr(object_id.rfind('_') + 1)));
}

// The stand-in of one real scene, in HM3D's layout under `scenes`:
// hm3d/val/<folder>/<name>.basis.glb and <name>.semantic.{glb,txt}.
void write_stand_in(const nlohmann::json& file, const std::string& scenes) {
  const std::string scene_id = file.at("episodes")[0].at("scene_id").get<std::string>();
  const float floor_y = file.at("episodes")[0].at("start_position")[1].get<float>();
  // the floor: every start and view point of the start's storey, with 1.5 m around
  Box3f floor;
  const auto on_storey = [&](const Vec3f& p) { return std::abs(p.y() - floor_y) < 1.0f; };
  for (const nlohmann::json& episode : file.at("episodes")) floor.extend(vec(episode.at("start_position")));
  for (const auto& [key, instances] : file.at("goals").items()) {
    for (const nlohmann::json& instance : instances) {
      for (const nlohmann::json& view : instance.at("view_points")) {
        const Vec3f p = vec(view.at("agent_state").at("position"));
        if (on_storey(p)) floor.extend(p);
      }
    }
  }
  TriangleMesh mesh;
  const std::uint32_t grey = add_material(&mesh, "floor", Vec3f(0.6f, 0.6f, 0.6f));
  add_box(&mesh, Vec3f(floor.min_m.x() - 1.5f, floor_y - 0.2f, floor.min_m.z() - 1.5f),
          Vec3f(floor.max_m.x() + 1.5f, floor_y - 0.01f, floor.max_m.z() + 1.5f), grey);
  std::vector<std::uint32_t> instance_of_material = {0};
  std::vector<sim::SemanticObject> objects;
  for (const auto& [key, instances] : file.at("goals").items()) {
    for (const nlohmann::json& instance : instances) {
      const std::string object_id = instance.at("object_id").get<std::string>();
      const Vec3f centre = vec(instance.at("position"));
      const std::uint32_t id = semantic_id(object_id);
      const std::uint32_t material = add_material(&mesh, object_id, Vec3f(0.8f, 0.3f, 0.2f));
      add_box(&mesh, centre - Vec3f::Constant(0.1f), centre + Vec3f::Constant(0.1f), material);
      instance_of_material.resize(material + 1, 0);
      instance_of_material[material] = id;
      objects.push_back({id, (id * 0x9E3779u) & 0xFFFFFFu, instance.at("object_category").get<std::string>(), -1});
    }
  }
  // "hm3d/val//00800-TEEsavR23oF/TEEsavR23oF.basis.glb"
  const fs::path mesh_path = fs::path(scenes) / fs::path(scene_id).lexically_normal();
  const std::string name = mesh_path.stem().stem().string();  // without .basis
  const std::string glb = write_hm3d_scene(mesh_path.parent_path().string(), name, mesh,
                                           instances_by_material(mesh, instance_of_material),
                                           sim::SemanticAnnotations(std::move(objects)));
  fs::rename(glb, mesh_path);
}

}  // namespace

TEST_CASE("real GOAT-Bench files: every subtask runs on stand-in scenes, image goals rendered from their cameras",
          "[cli][long]") {
  const std::string split = source_dir() + "/../shared/reference/goat_bench/val_unseen";
  if (!fs::is_directory(split + "/content")) {
    WARN("GOAT-Bench reference files absent (" << split << "/content): test skipped");
    return;
  }
  const TempDir dir("stegnav-real-goat");
  const std::string scenes = dir.path("scenes"), episodes = dir.path("episodes");
  fs::create_directories(episodes + "/content");
  std::map<std::string, int> subtasks_of;  // by modality
  int subtasks = 0;
  for (const char* scene : kReferenceScenes) {
    const std::string file = split + "/content/" + scene + ".json.gz";
    REQUIRE(fs::is_regular_file(file));
    const nlohmann::json real = read_gz_json(file);
    for (const nlohmann::json& episode : real.at("episodes")) {
      for (const nlohmann::json& task : episode.at("tasks")) ++subtasks_of[task[1].get<std::string>()], ++subtasks;
    }
    write_stand_in(real, scenes);
    fs::copy_file(file, episodes + "/content/" + scene + ".json.gz");  // the real file, as it is
  }
  REQUIRE(subtasks == 149);
  REQUIRE(subtasks_of["image"] == 43);

  const std::string out = dir.path("oracle");
  const CommandResult run = stegnav_in_source("eval --config configs/default.json --agent oracle --threads 2 --scenes " +
                                              shell_quote(scenes) + " --episodes " + shell_quote(episodes) + " --out " +
                                              shell_quote(out));
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  int lines = 0, crashed = 0, images = 0, image_successes = 0, successes = 0;
  for (const nlohmann::json& line : read_jsonl(out + "/subtasks.jsonl")) {
    ++lines;
    crashed += line.at("crashed").get<bool>();
    successes += line.at("success").get<bool>();
    if (line.at("modality") == "image") {
      ++images;
      image_successes += line.at("success").get<bool>();
    }
    INFO(line.dump());
    CHECK(line.at("failure_reason").get<std::string>().find("image") == std::string::npos);
  }
  CHECK(lines == 149);
  CHECK(crashed == 0);
  CHECK(images == 43);
  // the oracle walks to the view points: every subtask succeeds, image ones too
  CHECK(image_successes == images);
  CHECK(successes >= 0.95 * lines);
}

}  // namespace stegnav::test
