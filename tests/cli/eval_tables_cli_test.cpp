// `stegnav tables` and `stegnav merge` on run folders written here by hand
// (plain JSON: the CLI tests do not link the eval stage).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "support/eval_runs.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

nlohmann::json manifest(int shard_index, int shard_count) {
  return {{"config", {{"agent", {{"max_steps", 500}}}}},
          {"seeds", {{"detector", 1}}},
          {"version", "test"},
          {"git_revision", "test"},
          {"vlm", {{"backend", "offline"}, {"model", ""}}},
          {"protocol", "paper"},
          {"profile", "paper"},
          {"agent", "stegnav"},
          {"ablation", "full"},
          {"scenes_dir", "scenes/val"},
          {"episodes_dir", "episodes/goat_small"},
          {"shard", {{"index", shard_index}, {"count", shard_count}}},
          {"host", "test"},
          {"start_time", "2026-01-01T00:00:00Z"},
          {"command_line", {"stegnav", "eval"}},
          {"prompt_hashes", nlohmann::json::object()},
          {"resumes", nlohmann::json::array()},
          {"merged_from", nlohmann::json::array()}};
}

// a successful subtask stops 0.5 m away (success under the paper's 1.0 m), a failed one 3 m away
nlohmann::json subtask(const std::string& scene, int index, const char* modality, bool success, double spl) {
  return {{"scene", scene}, {"episode", "0"}, {"index", index}, {"modality", modality}, {"category", "bed"},
          {"success", success}, {"spl", spl}, {"d0", 4.0}, {"path_length", success ? 4.0 / spl : 6.0},
          {"stop_distance", success ? 0.5 : 3.0}, {"actions", 50}, {"steps", 4}, {"called_stop", true},
          {"vlm_calls", 4}, {"prompt_tokens", 100}, {"completion_tokens", 10}, {"tokens", 110}, {"vlm_retries", 0},
          {"vlm_fallbacks", 0}, {"wall_seconds", 1.0},
          {"error_category", success ? "none" : "target_grounding_failure"},
          {"failure_reason", success ? "" : "wrong instance"}, {"crashed", false}};
}

// one scene's episode "0": object success (spl 0.5), description failure, image success (spl 1.0)
void write_shard(const std::string& dir, const std::string& scene, int shard_index, int shard_count) {
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/manifest.json") << manifest(shard_index, shard_count).dump(2);
  std::ofstream subtasks(dir + "/subtasks.jsonl");
  subtasks << subtask(scene, 0, "object", true, 0.5).dump() << "\n"
           << subtask(scene, 1, "description", false, 0.0).dump() << "\n"
           << subtask(scene, 2, "image", true, 1.0).dump() << "\n";
  std::ofstream(dir + "/episodes.jsonl")
      << nlohmann::json({{"scene", scene}, {"episode", "0"}, {"subtasks", 3}, {"successes", 2}, {"mean_spl", 0.5},
                         {"wall_seconds", 3.0}, {"crashed", false}, {"error", ""}})
             .dump()
      << "\n";
}

}  // namespace

TEST_CASE("eval tables cli: merge two shards, then tables of the merged run", "[cli]") {
  const TempDir dir;
  write_shard(dir.path("shard0"), "sceneA", 0, 2);
  write_shard(dir.path("shard1"), "sceneB", 1, 2);
  const CommandResult merged =
      run_stegnav("merge " + shell_quote(dir.path("shard0")) + " " + shell_quote(dir.path("shard1")) + " --out " +
              shell_quote(dir.path("merged")));
  INFO(merged.stderr_text);
  REQUIRE(merged.exit_code == 0);
  CHECK_THAT(merged.stdout_text, Catch::Contains("merged 2 shard(s) of 2"));
  CHECK_THAT(merged.stdout_text, Catch::Contains("2 episodes, 6 subtasks"));
  const nlohmann::json summary = nlohmann::json::parse(read_text(dir.path("merged/summary.json")));
  CHECK(summary.at("subtasks") == 6);
  CHECK(summary.at("success_rate").get<double>() == Approx(4.0 / 6));
  CHECK(summary.at("spl").get<double>() == Approx(3.0 / 6));
  CHECK(nlohmann::json::parse(read_text(dir.path("merged/manifest.json"))).at("merged_from").size() == 2);

  const CommandResult tables = run_stegnav("tables " + shell_quote(dir.path("merged")) + " --out " + shell_quote(dir.path("t")));
  INFO(tables.stderr_text);
  REQUIRE(tables.exit_code == 0);
  // overall 4/6 and 3/6; object 2/2 with SPL 0.5; language 0; image 2/2 with SPL 1.0
  const std::string row = "| stegnav (full) | merged | ✓ | 66.7 | 50.0 | 100.0 | 50.0 | 0.0 | 0.0 | 100.0 | 100.0 |";
  CHECK_THAT(tables.stdout_text, Catch::Contains(row));
  CHECK_THAT(read_text(dir.path("t/main_results.md")), Catch::Contains(row));
  CHECK_THAT(read_text(dir.path("t/main_results.csv")), Catch::Contains("stegnav (full),merged,yes,66.7,50.0,100.0"));
  CHECK_THAT(read_text(dir.path("t/main_results.tex")), Catch::Contains("stegnav (full) & merged & \\cmark & 66.7 & 50.0"));
  CHECK_THAT(read_text(dir.path("t/errors.md")), Catch::Contains("| Target grounding failure | 2 | 100.0 | 22 | 16 |"));
  CHECK(std::filesystem::file_size(dir.path("t/errors.png")) > 1000);
  CHECK(std::filesystem::file_size(dir.path("t/sr_spl.png")) > 1000);
}

TEST_CASE("eval tables cli: merge refuses a subtask in two shards", "[cli]") {
  const TempDir dir;
  write_shard(dir.path("shard0"), "sceneA", 0, 2);
  write_shard(dir.path("shard1"), "sceneA", 1, 2);
  const CommandResult result =
      run_stegnav("merge " + shell_quote(dir.path("shard0")) + " " + shell_quote(dir.path("shard1")) + " --out " +
              shell_quote(dir.path("merged")));
  CHECK(result.exit_code == 1);
  CHECK_THAT(result.stderr_text, Catch::Contains("stegnav merge: error: merge: subtask 0 of episode 0 of scene sceneA is in both"));
  CHECK_FALSE(std::filesystem::exists(dir.path("merged/summary.json")));
}

TEST_CASE("eval tables cli: bad input is one line and exit code 1", "[cli]") {
  const TempDir dir;
  const CommandResult none = run_stegnav("tables --out " + shell_quote(dir.path("t")));
  CHECK(none.exit_code == 1);
  CHECK_THAT(none.stderr_text, Catch::Contains("expected run folders and/or --sweep"));
  const CommandResult missing = run_stegnav("tables " + shell_quote(dir.path("nothing")) + " --out " + shell_quote(dir.path("t")));
  CHECK(missing.exit_code == 1);
  CHECK_THAT(missing.stderr_text, Catch::Contains("nothing/manifest.json: cannot open file"));
  CHECK(run_stegnav("merge --help").exit_code == 0);
  CHECK_THAT(run_stegnav("tables --help").stdout_text, Catch::Contains("usage: stegnav tables RUN_DIR..."));
}

}  // namespace stegnav::test
