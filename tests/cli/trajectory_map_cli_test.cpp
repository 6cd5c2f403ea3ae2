// `stegnav tables` draws bird's-eye trajectory maps of chosen subtasks from a
// run's traces: a generated house, one GOAT episode, the frontier baseline.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stegnav/core/image_io.hpp"
#include "support/eval_runs.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

namespace fs = std::filesystem;

// one house, one episode and a frontier run on it, made once for this file
const std::string& run_dir() {
  static TempDir dir("stegnav-trajectory-cli");
  static bool made = false;
  if (!made) {
    const std::string root = dir.root();
    make_tiny_split(root, 1);
    const CommandResult eval = stegnav_in_source(
        "eval --config configs/default.json --agent frontier --max-episodes 1 --threads 1 --scenes " +
        shell_quote(root + "/scenes") + " --episodes " + shell_quote(root + "/episodes") + " --out " +
        shell_quote(root + "/run"));
    INFO(eval.stderr_text);
    REQUIRE(eval.exit_code == 0);
    made = true;
  }
  static const std::string run = dir.root() + "/run";
  return run;
}

// the trace file stem of each (scene, episode), from the traces themselves
std::map<std::pair<std::string, std::string>, std::string> trace_stems(const std::string& run) {
  std::map<std::pair<std::string, std::string>, std::string> stems;
  for (const fs::directory_entry& entry : fs::directory_iterator(run + "/traces")) {
    if (entry.path().extension() != ".json") continue;
    const nlohmann::json trace = nlohmann::json::parse(std::ifstream(entry.path()));
    stems[{trace.at("scene").get<std::string>(), trace.at("episode").get<std::string>()}] = entry.path().stem().string();
  }
  return stems;
}

// the maps the issue asks for: the first success, the first failure of each
// category, at most 6; with the metres each subtask walked
std::map<std::string, double> expected_walks(const std::string& run) {
  const auto stems = trace_stems(run);
  std::map<std::string, double> names;
  bool success_seen = false;
  std::set<std::string> categories_seen;
  for (const nlohmann::json& line : read_jsonl(run + "/subtasks.jsonl")) {
    if (names.size() == 6) break;
    const bool success = line.at("success").get<bool>();
    const std::string category = line.at("error_category").get<std::string>();
    const bool first = success ? !success_seen : categories_seen.insert(category).second;
    success_seen |= success;
    if (!first) continue;
    const auto stem = stems.find({line.at("scene").get<std::string>(), line.at("episode").get<std::string>()});
    REQUIRE(stem != stems.end());
    names[stem->second + "_" + std::to_string(line.at("index").get<int>()) + ".png"] =
        line.at("path_length").get<double>();
  }
  return names;
}

std::set<std::string> expected_maps(const std::string& run) {
  std::set<std::string> names;
  for (const auto& [name, walked_m] : expected_walks(run)) names.insert(name);
  return names;
}

std::set<std::string> pngs_in(const std::string& folder) {
  std::set<std::string> names;
  if (!fs::is_directory(folder)) return names;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) names.insert(entry.path().filename().string());
  return names;
}

// pixels of a strong colour, the path's blue and the targets' red, on the map
// itself: below the 46 px title, above the 24 px legend (which shows both)
struct ColourCounts {
  size_t blue = 0, red = 0;
};
ColourCounts count_colours(const RgbImage& image) {
  ColourCounts counts;
  for (int y = 46; y < image.height() - 24; ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const int r = image.at(x, y, 0), g = image.at(x, y, 1), b = image.at(x, y, 2);
      counts.blue += b > 180 && r < 80 && g < 110;
      counts.red += r > 180 && g < 60 && b < 60;
    }
  }
  return counts;
}

}  // namespace

TEST_CASE("trajectory maps cli: tables draws the chosen subtasks with path and targets", "[cli]") {
  const std::string run = run_dir();
  TempDir out_dir("stegnav-trajectory-out");
  const std::string out = out_dir.root() + "/tables";
  const CommandResult tables = stegnav_in_source("tables " + shell_quote(run) + " --out " + shell_quote(out));
  INFO(tables.stderr_text);
  REQUIRE(tables.exit_code == 0);
  CHECK(tables.stderr_text.find("warning") == std::string::npos);

  const std::map<std::string, double> walks = expected_walks(run);
  const std::set<std::string> expected = expected_maps(run);
  REQUIRE(!expected.empty());
  const std::string folder = out + "/trajectories/run";
  CHECK(pngs_in(folder) == expected);
  size_t walked = 0;
  for (const auto& [name, walked_m] : walks) {
    INFO(name << ": walked " << walked_m << " m");
    const RgbImage image = read_rgb_image(folder + "/" + name);
    // a few metres of house at 40 px a metre, with the title and legend
    CHECK(image.width() >= 200);
    CHECK(image.width() <= 4000);
    CHECK(image.height() >= 200);
    CHECK(image.height() <= 4000);
    const ColourCounts colours = count_colours(image);
    // the path, where the subtask walked (one that stops where it starts draws none)
    if (walked_m >= 1.0) {
      CHECK(colours.blue > 20);
      ++walked;
    }
    CHECK(colours.red > 10);
  }
  // the run's own trajectory decides which subtasks are chosen (a clang build
  // walks another one); when none of them walked 1 m the path colour is not checked
  if (walked == 0) WARN("no chosen subtask walked 1 m in this run: the path colour was not checked");
}

TEST_CASE("trajectory maps cli: --trajectories limits the maps and 0 draws none", "[cli]") {
  const std::string run = run_dir();
  TempDir out_dir("stegnav-trajectory-limit");
  const CommandResult one = stegnav_in_source("tables " + shell_quote(run) + " --trajectories 1 --out " +
                                              shell_quote(out_dir.path("one")));
  INFO(one.stderr_text);
  REQUIRE(one.exit_code == 0);
  const std::set<std::string> expected = expected_maps(run);
  REQUIRE(!expected.empty());
  const std::set<std::string> drawn = pngs_in(out_dir.path("one") + "/trajectories/run");
  REQUIRE(drawn.size() == 1);
  CHECK(expected.count(*drawn.begin()) == 1);

  const CommandResult none = stegnav_in_source("tables " + shell_quote(run) + " --trajectories 0 --out " +
                                               shell_quote(out_dir.path("none")));
  REQUIRE(none.exit_code == 0);
  CHECK(fs::is_regular_file(out_dir.path("none") + "/main_results.csv"));
  CHECK(!fs::exists(out_dir.path("none") + "/trajectories"));

  const CommandResult negative = stegnav_in_source("tables " + shell_quote(run) + " --trajectories -1 --out " +
                                                   shell_quote(out_dir.path("bad")));
  CHECK(negative.exit_code == 1);
  CHECK(negative.stderr_text.find("--trajectories = -1") != std::string::npos);
}

TEST_CASE("trajectory maps cli: a run without traces warns once and still gets its tables", "[cli]") {
  const std::string run = run_dir();
  TempDir copy_dir("stegnav-trajectory-notraces");
  const std::string bare = copy_dir.path("bare");
  fs::create_directories(bare);
  for (const char* file : {"manifest.json", "subtasks.jsonl", "episodes.jsonl"}) {
    fs::copy_file(run + "/" + file, bare + "/" + file);
  }
  const CommandResult tables =
      stegnav_in_source("tables " + shell_quote(bare) + " --out " + shell_quote(copy_dir.path("out")));
  INFO(tables.stderr_text);
  REQUIRE(tables.exit_code == 0);
  CHECK(fs::is_regular_file(copy_dir.path("out") + "/main_results.csv"));
  CHECK(!fs::exists(copy_dir.path("out") + "/trajectories"));
  const std::string& text = tables.stderr_text;
  size_t warning_lines = 0;
  for (size_t at = text.find("warning"); at != std::string::npos; at = text.find("warning", at + 1)) ++warning_lines;
  CHECK(warning_lines == 1);
  CHECK(text.find("no traces/") != std::string::npos);
}

}  // namespace stegnav::test
