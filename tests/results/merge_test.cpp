#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "results/result_fixtures.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/results/merge.hpp"
#include "stegnav/results/result_store.hpp"
#include "stegnav/results/run_summary.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
TEST_CASE("merge: two shards merged equal the single run", "[results]") {
  const TempDir dir;
  const auto episodes = make_episodes(3, 2);
  write_run(dir.path("single"), make_manifest(), episodes, 90.0);
  std::vector<std::vector<results::SubtaskResult>> shard0, shard1;
  for (size_t e = 0; e < episodes.size(); ++e) (e % 2 ? shard1 : shard0).push_back(episodes[e]);
  write_run(dir.path("shard0"), make_manifest("paper", {0, 2}), shard0, 50.0);
  write_run(dir.path("shard1"), make_manifest("paper", {1, 2}), shard1, 40.0);

  const results::MergeReport report = results::merge_runs({dir.path("shard1"), dir.path("shard0")}, dir.path("merged"));
  CHECK(report.shards == 2);
  CHECK(report.missing_shards.empty());
  CHECK(report.episodes == 6);
  CHECK(report.subtasks == 18);
  const nlohmann::json merged = read_json_file(dir.path("merged/summary.json"));
  const nlohmann::json single = read_json_file(dir.path("single/summary.json"));
  CHECK(results::comparable_summary(merged) == results::comparable_summary(single));
  CHECK(merged.at("wall_seconds") == 50.0);  // the longer shard
  CHECK(merged.at("timing").at("timed_subtasks") == 18);
  CHECK(merged.at("timing").at("subtasks_per_hour").get<double>() == Approx(18 * 3600.0 / 50.0));
  // the lines too, sorted like the single run's
  const results::RunResults a = results::read_run_results(dir.path("merged"));
  const results::RunResults b = results::read_run_results(dir.path("single"));
  CHECK(a.subtask_lines == b.subtask_lines);
  CHECK(a.episode_lines == b.episode_lines);
  const results::Manifest manifest = results::read_manifest(dir.path("merged"));
  CHECK(manifest.shard.count == 1);
  REQUIRE(manifest.merged_from.size() == 2);
  CHECK(manifest.merged_from[0].folder == dir.path("shard1"));
  CHECK(manifest.merged_from[0].shard.index == 1);
}

TEST_CASE("merge: a resumed shard's rate counts only what its last process ran", "[results]") {
  const TempDir dir;
  const auto episodes = make_episodes(2, 2);  // 4 episodes of 3 subtasks
  write_run(dir.path("shard0"), make_manifest("paper", {0, 2}), {episodes[0], episodes[2]}, 30.0);
  write_run(dir.path("shard1"), make_manifest("paper", {1, 2}), {episodes[1], episodes[3]}, 20.0);
  // shard 0's last process resumed after its first episode: it timed 3 of its 6
  nlohmann::json resumed = read_json_file(dir.path("shard0/summary.json"));
  resumed["timing"]["timed_subtasks"] = 3;
  write_json_file(dir.path("shard0/summary.json"), resumed);
  results::merge_runs({dir.path("shard0"), dir.path("shard1")}, dir.path("merged"));
  const nlohmann::json merged = read_json_file(dir.path("merged/summary.json"));
  CHECK(merged.at("subtasks") == 12);
  CHECK(merged.at("timing").at("timed_subtasks") == 9);
  CHECK(merged.at("timing").at("subtasks_per_hour").get<double>() == Approx(9 * 3600.0 / 30.0));
}

TEST_CASE("merge: a subtask in two shards is an error naming both", "[results]") {
  const TempDir dir;
  const auto episodes = make_episodes(1, 3);
  write_run(dir.path("a"), make_manifest("paper", {0, 2}), {episodes[0], episodes[1]}, 1.0);
  write_run(dir.path("b"), make_manifest("paper", {1, 2}), {episodes[1], episodes[2]}, 1.0);
  CHECK_THROWS_WITH(results::merge_runs({dir.path("a"), dir.path("b")}, dir.path("out")),
                    Catch::Contains("subtask 0 of episode e1 of scene s0 is in both " + dir.path("a") + " and " +
                                    dir.path("b")));
}

TEST_CASE("merge: incompatible manifests and repeated shards are refused", "[results]") {
  const TempDir dir;
  const auto episodes = make_episodes(1, 2);
  results::Manifest other = make_manifest("paper", {1, 2});
  other.agent = "frontier";
  write_run(dir.path("a"), make_manifest("paper", {0, 2}), {episodes[0]}, 1.0);
  write_run(dir.path("b"), other, {episodes[1]}, 1.0);
  write_run(dir.path("c"), make_manifest("paper", {0, 2}), {episodes[1]}, 1.0);
  CHECK_THROWS_WITH(results::merge_runs({dir.path("a"), dir.path("b")}, dir.path("out")),
                    Catch::Contains("agent is \"frontier\" here but \"stegnav\" in "));
  CHECK_THROWS_WITH(results::merge_runs({dir.path("a"), dir.path("c")}, dir.path("out")),
                    Catch::Contains("are the same shard 0/2"));
  // one shard of two merges with a note of the missing one
  const results::MergeReport report = results::merge_runs({dir.path("a")}, dir.path("out"));
  CHECK(report.missing_shards == std::vector<int>{1});
  // and the out folder now holds results
  CHECK_THROWS_WITH(results::merge_runs({dir.path("a")}, dir.path("out")), Catch::Contains("already holds results"));
}

}  // namespace stegnav::test
