// `stegnav eval` end to end, as a user runs it from the source tree: a
// generated house, one GOAT episode, STEGNav with the offline reasoner.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "support/eval_runs.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

// one house and one episode, made once for the tests of this file
const std::string& split_root() {
  static TempDir dir("stegnav-eval-cli");
  static bool made = false;
  if (!made) {
    make_tiny_split(dir.root(), 1);
    made = true;
  }
  return dir.root();
}

std::string eval_command(const std::string& out, const std::string& extra = "") {
  const std::string root = split_root();
  return "eval --config configs/default.json --scenes " + shell_quote(root + "/scenes") + " --episodes " +
         shell_quote(root + "/episodes") + " --out " + shell_quote(out) + " --threads 1 " + extra;
}

}  // namespace

TEST_CASE("eval cli: a STEGNav run writes the result files the issue lists", "[cli]") {
  TempDir out_dir("stegnav-eval-out");
  const std::string out = out_dir.root() + "/run";
  const CommandResult run = stegnav_in_source(eval_command(out, "--max-episodes 1"));
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  CHECK(run.stdout_text.find("SR ") != std::string::npos);

  const nlohmann::json manifest = nlohmann::json::parse(std::ifstream(out + "/manifest.json"));
  for (const char* key : {"config", "seeds", "git_revision", "version", "vlm", "protocol", "profile", "host",
                          "start_time", "prompt_hashes"}) {
    CHECK(manifest.contains(key));
  }
  CHECK(manifest.at("vlm").at("backend") == "offline");
  CHECK(manifest.at("profile") == "default");
  CHECK(manifest.at("prompt_hashes").size() == 6);

  const std::vector<nlohmann::json> subtasks = read_jsonl(out + "/subtasks.jsonl");
  REQUIRE(!subtasks.empty());
  const std::set<std::string> required = {"scene", "episode", "index", "modality", "category", "success", "spl",
                                          "d0", "path_length", "actions", "steps", "vlm_calls", "tokens",
                                          "error_category", "failure_reason"};
  int successes = 0;
  for (const nlohmann::json& s : subtasks) {
    for (const std::string& key : required) CHECK(s.contains(key));
    CHECK(s.at("actions").get<int>() <= 500);
    CHECK(s.at("vlm_calls").get<int>() > 0);  // STEGNav asked its VLM
    successes += s.at("success").get<bool>();
    if (!s.at("success").get<bool>()) CHECK(s.at("error_category") != "none");
  }
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(out + "/summary.json"));
  CHECK(summary.at("subtasks") == subtasks.size());
  CHECK(summary.at("success_rate").get<double>() == Approx(double(successes) / subtasks.size()));
  CHECK(summary.at("spl").get<double>() >= 0.0);
  CHECK(summary.at("spl").get<double>() <= summary.at("success_rate").get<double>() + 1e-9);
  CHECK(read_jsonl(out + "/episodes.jsonl").size() == 1);
  CHECK(std::filesystem::exists(out + "/traces"));
  CHECK(!std::filesystem::is_empty(out + "/traces"));
  // the agent's bird's-eye map of each subtask, beside its trace
  int maps = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out + "/traces")) {
    maps += entry.path().extension() == ".png";
  }
  CHECK(maps == static_cast<int>(subtasks.size()));

  // a resume of a finished run changes nothing
  const CommandResult again = stegnav_in_source(eval_command(out, "--max-episodes 1 --resume"));
  INFO(again.stderr_text);
  REQUIRE(again.exit_code == 0);
  CHECK(read_jsonl(out + "/subtasks.jsonl").size() == subtasks.size());
  CHECK(comparable_summary(out) == summary_without_clock(summary));
  // and keeps the clock of the run that finished it
  const nlohmann::json resumed = nlohmann::json::parse(read_text(out + "/summary.json"));
  CHECK(resumed.at("wall_seconds") == summary.at("wall_seconds"));
  CHECK(resumed.at("timing") == summary.at("timing"));

  // a second run into the same folder without --resume is refused
  const CommandResult refused = stegnav_in_source(eval_command(out, "--max-episodes 1"));
  CHECK(refused.exit_code == 1);

  // the manifest names every data file the run read, with its SHA-256
  const nlohmann::json files = manifest.at("files");
  for (const char* role : {"prompt grounding.txt", "prompt navigation.txt", "priors agent room_categories",
                           "priors offline reasoner", "priors offline room_categories"}) {
    INFO(role);
    REQUIRE(files.contains(role));
    CHECK(files.at(role).at("sha256").get<std::string>().size() == 64);
  }
  size_t episode_files = 0, scene_files = 0;
  for (auto it = files.begin(); it != files.end(); ++it) {
    episode_files += it.key().rfind("episodes ", 0) == 0;
    scene_files += it.key().rfind("scene ", 0) == 0;
  }
  CHECK(episode_files == 1);
  CHECK(scene_files == 3);  // the mesh, the semantic mesh and semantic.txt

  // --resume refuses another setting of any section, naming the field
  const std::string changed = out_dir.root() + "/changed.json";
  write_json(changed, default_config_with({{"detector", {{"calibrated", {{"false_positive_cell_rate", 0.2}}}}}}));
  const CommandResult other_config = stegnav_in_source(eval_command(out, "--max-episodes 1 --resume") +
                                                       " --config " + shell_quote(changed));
  CHECK(other_config.exit_code == 1);
  CHECK(other_config.stderr_text == "stegnav eval: error: --resume: detector.calibrated.false_positive_cell_rate is 0.2 "
                                    "here but 0.04 in " + out + "/manifest.json\n");
  // ... and a data file whose bytes changed (a prompt of another data root)
  const std::string data = out_dir.root() + "/data";
  std::filesystem::create_directories(data);
  std::filesystem::copy(source_dir() + "/configs", data + "/configs", std::filesystem::copy_options::recursive);
  std::filesystem::copy(source_dir() + "/templates", data + "/templates", std::filesystem::copy_options::recursive);
  std::ofstream(data + "/configs/prompts/grounding.txt", std::ios::app) << "\n";
  const CommandResult other_prompt = stegnav_in_source(eval_command(out, "--max-episodes 1 --resume"),
                                                       "STEGNAV_DATA_DIR=" + shell_quote(data));
  CHECK(other_prompt.exit_code == 1);
  CHECK_THAT(other_prompt.stderr_text,
             Catch::Contains("stegnav eval: error: --resume: file prompt grounding.txt is sha256 ") &&
                 Catch::Contains(" in " + out + "/manifest.json"));
  CHECK(read_jsonl(out + "/subtasks.jsonl").size() == subtasks.size());
}

TEST_CASE("eval cli: bad options give one clear line and exit 1", "[cli]") {
  TempDir out_dir("stegnav-eval-bad");
  const CommandResult ablation = stegnav_in_source(eval_command(out_dir.root() + "/a", "--ablation everything"));
  CHECK(ablation.exit_code == 1);
  CHECK(ablation.stderr_text.find("unknown ablation 'everything'") != std::string::npos);
  const CommandResult scenes = stegnav_in_source("eval --scenes /nonexistent --episodes /nonexistent --out " +
                                                 shell_quote(out_dir.root() + "/b"));
  CHECK(scenes.exit_code == 1);
  CHECK(scenes.stderr_text.find("/nonexistent") != std::string::npos);
}

TEST_CASE("eval cli: the frontier baseline runs without a VLM", "[cli]") {
  TempDir out_dir("stegnav-eval-frontier");
  const std::string out = out_dir.root() + "/run";
  const CommandResult run = stegnav_in_source(eval_command(out, "--max-episodes 1 --agent frontier"));
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  for (const nlohmann::json& s : read_jsonl(out + "/subtasks.jsonl")) CHECK(s.at("vlm_calls") == 0);
  const nlohmann::json manifest = nlohmann::json::parse(std::ifstream(out + "/manifest.json"));
  CHECK(manifest.at("agent") == "frontier");
}

TEST_CASE("eval cli: a .navmesh beside a scene's mesh is what the metrics measure on, hashed in the manifest", "[cli]") {
  TempDir dir("stegnav-eval-navmesh");
  make_tiny_split(dir.root(), 1);
  std::string mesh;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir.path("scenes"))) {
    const std::string path = entry.path().string();
    if (entry.path().extension() == ".glb" && path.find(".semantic.") == std::string::npos) mesh = path;
  }
  REQUIRE(!mesh.empty());
  const std::string navmesh = mesh.substr(0, mesh.size() - 4) + ".navmesh";
  const CommandResult made = run_stegnav("navmesh --scene " + shell_quote(mesh) + " --out " + shell_quote(navmesh) +
                                         " --agent-radius 0.17 --agent-height 1.41 --max-climb 0.1 --cell-height 0.05");
  INFO(made.stderr_text);
  REQUIRE(made.exit_code == 0);
  const std::string out = dir.path("run");
  const std::string eval = "eval --config configs/default.json --scenes " + shell_quote(dir.path("scenes")) +
                           " --episodes " + shell_quote(dir.path("episodes")) + " --out " + shell_quote(out) +
                           " --threads 1 --agent frontier --max-episodes 1";
  const CommandResult run = stegnav_in_source(eval);
  INFO(run.stderr_text);
  REQUIRE(run.exit_code == 0);
  CHECK(run.stderr_text.find("baked with other settings") == std::string::npos);  // read, not rebaked
  const nlohmann::json manifest = nlohmann::json::parse(std::ifstream(out + "/manifest.json"));
  const std::string role = "scene " + std::filesystem::path(navmesh).lexically_relative(dir.path("scenes")).generic_string();
  REQUIRE(manifest.at("files").contains(role));
  CHECK(manifest.at("files").at(role).at("sha256").get<std::string>().size() == 64);
  CHECK(manifest.at("config").at("navmesh_source") == "auto");
  for (const nlohmann::json& s : read_jsonl(out + "/subtasks.jsonl")) CHECK(s.at("d0").get<double>() > 0.0);
  // the file changed (another agent's): --resume refuses, naming it
  REQUIRE(run_stegnav("navmesh --scene " + shell_quote(mesh) + " --out " + shell_quote(navmesh) + " --agent-radius 0.3")
              .exit_code == 0);
  const CommandResult resumed = stegnav_in_source(eval + " --resume");
  CHECK(resumed.exit_code == 1);
  CHECK(resumed.stderr_text.find("--resume: file " + role) != std::string::npos);
}
}  // namespace stegnav::test
