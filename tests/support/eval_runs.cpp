#include "support/eval_runs.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"

namespace stegnav::test {

CommandResult run_stegnav(const std::string& arguments) {
  return run_command(shell_quote(stegnav_binary()) + " " + arguments);
}

std::string stegnav_in_source_command(const std::string& arguments, const std::string& environment) {
  return "cd " + shell_quote(source_dir()) + " && " + environment + (environment.empty() ? "" : " ") +
         shell_quote(stegnav_binary()) + " " + arguments;
}

CommandResult stegnav_in_source(const std::string& arguments, const std::string& environment) {
  return run_command(stegnav_in_source_command(arguments, environment));
}

namespace {

// generates the tiny split under `root` with stegnav itself
void generate_tiny_split(const std::string& root, int episodes_per_scene) {
  const CommandResult scenes =
      stegnav_in_source("gen-scenes --out " + shell_quote(root) + " --count 1 --seed 11 --min-rooms 3 --max-rooms 4 --storeys 1");
  INFO(scenes.stderr_text);
  REQUIRE(scenes.exit_code == 0);
  const CommandResult episodes = stegnav_in_source("gen-episodes --scenes " + shell_quote(root + "/scenes/val") +
                                                   " --out " + shell_quote(root + "/episodes") +
                                                   " --kind goat --episodes-per-scene " + std::to_string(episodes_per_scene) + " --seed 3");
  INFO(episodes.stderr_text);
  REQUIRE(episodes.exit_code == 0);
}

}  // namespace

void make_tiny_split(const std::string& root, int episodes_per_scene) {
  // ctest generates the split once (the fixture "cli: the shared tiny split
  // is generated") into $STEGNAV_TEST_SPLIT/<episodes per scene>/: copied
  // from there, byte for byte what the commands below would write
  const char* shared = std::getenv("STEGNAV_TEST_SPLIT");
  const std::filesystem::path made = shared != nullptr ? std::filesystem::path(shared) / std::to_string(episodes_per_scene)
                                                       : std::filesystem::path();
  if (!made.empty() && std::filesystem::is_directory(made / "episodes") && std::filesystem::is_directory(made / "scenes")) {
    std::filesystem::create_directories(root);
    for (const char* part : {"scenes", "episodes"}) {
      std::filesystem::copy(made / part, std::filesystem::path(root) / part, std::filesystem::copy_options::recursive);
    }
    return;
  }
  generate_tiny_split(root, episodes_per_scene);
}

int tiny_split_subtasks(const std::string& root) {
  int subtasks = 0;
  for (const auto& entry : std::filesystem::directory_iterator(root + "/episodes/content")) {
    if (entry.path().string().size() < 8 || entry.path().string().rfind(".json.gz") != entry.path().string().size() - 8) {
      continue;
    }
    const CommandResult unzipped = run_command("gzip -dc " + shell_quote(entry.path().string()));
    REQUIRE(unzipped.exit_code == 0);
    const nlohmann::json file = nlohmann::json::parse(unzipped.stdout_text);
    for (const nlohmann::json& episode : file.at("episodes")) {
      subtasks += static_cast<int>(episode.at("tasks").size());
    }
  }
  return subtasks;
}

nlohmann::json default_config_with(const nlohmann::json& changes) {
  nlohmann::json config = nlohmann::json::parse(read_text(source_dir() + "/configs/default.json"));
  config.merge_patch(changes);
  return config;
}

void write_json(const std::string& path, const nlohmann::json& value) {
  std::ofstream out(path);
  out << value.dump(2) << "\n";
  if (!out) throw Error(cat(path, ": cannot write"));
}

void write_text(const std::string& path, const std::string& text) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  std::ofstream out(path, std::ios::binary);
  out << text;
  REQUIRE(out.good());
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> non_empty_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

std::vector<nlohmann::json> read_jsonl(const std::string& path) {
  std::vector<nlohmann::json> lines;
  for (const std::string& line : non_empty_lines(read_text(path))) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

std::vector<std::string> lines_without_clock(const std::string& path) {
  std::vector<std::string> lines;
  for (nlohmann::json line : read_jsonl(path)) {
    line.erase("wall_seconds");
    lines.push_back(line.dump());
  }
  std::sort(lines.begin(), lines.end());
  return lines;
}

SubtaskKey subtask_key(const nlohmann::json& line) {
  return {line.at("scene").get<std::string>(), line.at("episode").get<std::string>(), line.at("index").get<int>()};
}

nlohmann::json summary_without_clock(nlohmann::json summary) {
  summary.erase("wall_seconds");
  summary.erase("timing");
  return summary;
}

nlohmann::json comparable_summary(const std::string& run_dir) {
  return summary_without_clock(nlohmann::json::parse(read_text(run_dir + "/summary.json")));
}

std::vector<std::string> files_under(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file()) files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace stegnav::test
