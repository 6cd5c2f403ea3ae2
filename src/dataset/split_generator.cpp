#include "stegnav/dataset/split_generator.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "stegnav/core/config_fields.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/core/version.hpp"
#include "stegnav/dataset/goat_io.hpp"
#include "stegnav/dataset/split_layout.hpp"
#include "stegnav/core/elapsed.hpp"

namespace stegnav::dataset {
namespace {

namespace fs = std::filesystem;

// A stable 64-bit hash of a name (FNV-1a), mixed with the seed (splitmix64).
std::uint64_t scene_seed(std::uint64_t seed, const std::string& name) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : name) h = (h ^ c) * 1099511628211ull;
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull + h;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

std::string folder_scene_name(const std::string& folder) {
  const size_t dash = folder.find('-');
  return dash == std::string::npos ? folder : folder.substr(dash + 1);
}

SceneGenerationRecord generate_scene(const std::string& folder, const std::string& scenes_dir,
                                     const std::string& out_dir, const SplitGeneratorConfig& config,
                                     std::map<std::string, size_t>* objectnav_counts,
                                     std::vector<SubtaskRecord>* oracle_records) {
  const auto start = std::chrono::steady_clock::now();
  const std::string folder_name = fs::path(folder).filename().string();
  const std::string name = folder_scene_name(folder_name);
  const std::string split = fs::path(scenes_dir).lexically_normal().filename().string();
  const std::string scene_id = cat(split.empty() ? "scenes" : split, "/", folder_name, "/", name, ".glb");
  const GenerationScene scene(folder, scene_id, config.goals);

  SceneGenerationRecord record;
  record.scene = folder_name;
  record.file = content_file_path(out_dir, name);
  record.goals = scene.goals().size();
  for (const SceneGoal& goal : scene.goals()) record.view_points += goal.view_points.size();
  record.load_seconds = scene.load_seconds();
  record.view_point_seconds = scene.view_point_seconds();
  const std::uint64_t seed = scene_seed(config.seed, folder_name);
  if (config.kind == EpisodeKind::goat) {
    GoatGeneratorConfig goat = config.goat;
    goat.episodes = config.episodes_per_scene;
    GoatGenerationReport report;
    const ImageSink sink{(fs::path(out_dir) / "content").string(), name + "/images"};
    const GoatFile file = generate_goat_file(scene, goat, seed, sink, &report);
    write_goat_file(record.file, file);
    record.episodes = file.episodes.size();
    for (const GoatEpisode& episode : file.episodes) record.subtasks += episode.tasks.size();
    record.images = report.images;
    record.image_seconds = report.image_seconds;
    record.rejected = report.rejected;
    oracle_records->insert(oracle_records->end(), report.oracle_records.begin(), report.oracle_records.end());
  } else {
    ObjectNavGeneratorConfig objectnav = config.objectnav;
    objectnav.episodes = config.episodes_per_scene;
    ObjectNavGenerationReport report;
    const ObjectNavFile file = generate_objectnav_file(scene, objectnav, seed, objectnav_counts, &report);
    write_objectnav_file(record.file, file);
    record.rejected = report.rejected;
    oracle_records->insert(oracle_records->end(), report.oracle_records.begin(), report.oracle_records.end());
    record.episodes = record.subtasks = file.episodes.size();
  }
  record.seconds = seconds_since(start);
  return record;
}

}  // namespace

EpisodeKind parse_episode_kind(const std::string& name) {
  if (name == "goat") return EpisodeKind::goat;
  if (name == "objectnav") return EpisodeKind::objectnav;
  throw Error(cat("--kind = '", name, "': must be goat or objectnav"));
}

std::string to_string(EpisodeKind kind) { return kind == EpisodeKind::goat ? "goat" : "objectnav"; }

std::vector<std::string> scene_folders(const std::string& scenes_dir) {
  std::error_code error;
  if (!fs::is_directory(scenes_dir, error)) throw Error(cat(scenes_dir, ": no such folder"));
  std::vector<std::string> folders;
  for (const fs::directory_entry& entry : fs::directory_iterator(scenes_dir, error)) {
    if (!entry.is_directory()) continue;
    const std::string name = folder_scene_name(entry.path().filename().string());
    const fs::path base = entry.path() / name;
    const bool has_mesh = fs::is_regular_file(base.string() + ".glb");
    const bool has_info = fs::is_regular_file(base.string() + ".scene_info.json");
    // a generated scene folder without its mesh is an error, not a scene left out of the split
    if (has_info && !has_mesh) throw Error(cat(base.string(), ".glb: missing (beside ", name, ".scene_info.json)"));
    if (has_mesh && has_info) folders.push_back(entry.path().string());
  }
  if (folders.empty()) {
    throw Error(cat(scenes_dir, ": no scene folders (<NNNNN-name>/<name>.glb with <name>.scene_info.json; "
                                "gen-scenes writes them under <out>/scenes/<split>/)"));
  }
  std::sort(folders.begin(), folders.end());
  return folders;
}

SplitGenerationReport generate_split(const std::string& scenes_dir, const std::string& out_dir,
                                     const SplitGeneratorConfig& config, const SceneProgress& progress) {
  if (config.episodes_per_scene < 1) {
    throw Error(cat("--episodes-per-scene = ", config.episodes_per_scene, ": must be >= 1"));
  }
  config.goat.validate();
  const std::vector<std::string> folders = scene_folders(scenes_dir);
  std::error_code error;
  fs::create_directories(fs::path(out_dir) / "content", error);
  if (error) throw Error(cat(out_dir, "/content: cannot create folder: ", error.message()));
  const auto start = std::chrono::steady_clock::now();
  SplitGenerationReport report;
  std::map<std::string, size_t> objectnav_counts;
  for (const std::string& folder : folders) {
    report.scenes.push_back(generate_scene(folder, scenes_dir, out_dir, config, &objectnav_counts,
                                            &report.oracle_records));
    if (progress) progress(report.scenes.back(), report.scenes.size(), folders.size());
  }
  report.seconds = seconds_since(start);
  write_json_file((fs::path(out_dir) / "generation.json").string(), to_json(report, config));
  return report;
}

nlohmann::json to_json(const SplitGenerationReport& report, const SplitGeneratorConfig& config) {
  nlohmann::json scenes = nlohmann::json::array();
  size_t episodes = 0, subtasks = 0, images = 0;
  for (const SceneGenerationRecord& r : report.scenes) {
    episodes += r.episodes;
    subtasks += r.subtasks;
    images += r.images;
    scenes.push_back({{"scene", r.scene}, {"file", r.file}, {"episodes", r.episodes}, {"subtasks", r.subtasks},
                      {"goals", r.goals}, {"view_points", r.view_points}, {"images", r.images},
                      {"rejected_by_oracle", r.rejected},
                      {"load_seconds", r.load_seconds}, {"view_point_seconds", r.view_point_seconds},
                      {"image_seconds", r.image_seconds}, {"seconds", r.seconds}});
  }
  nlohmann::json oracle = nlohmann::json::object();
  for (const std::string& name : success_protocol_names()) {
    oracle[name] = to_json(summarise(report.oracle_records, success_protocol(name)));
  }
  return {{"stegnav_version", version_string()},
          {"kind", to_string(config.kind)},
          {"seed", config.seed},
          {"episodes_per_scene", config.episodes_per_scene},
          {"navmesh", config_to_json(config.goals.navmesh)},
          {"scenes", report.scenes.size()},
          {"episodes", episodes},
          {"subtasks", subtasks},
          {"images", images},
          {"seconds", report.seconds},
          {"seconds_per_scene", report.scenes.empty() ? 0.0 : report.seconds / report.scenes.size()},
          {"seconds_per_episode", episodes == 0 ? 0.0 : report.seconds / episodes},
          {"oracle", oracle},
          {"per_scene", scenes}};
}

}  // namespace stegnav::dataset
