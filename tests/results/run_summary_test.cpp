#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "results/result_fixtures.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/results/result_store.hpp"
#include "stegnav/results/run_summary.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

using dataset::Modality;

nlohmann::json summary_of(const results::ResultStore& store, double wall_seconds) {
  return results::to_json(results::summarise_run(store.subtasks(), store.episodes(), dataset::success_protocol("paper"),
                                           "paper", wall_seconds));
}

}  // namespace

TEST_CASE("run summary: exact SR and SPL overall, per modality and per episode", "[results]") {
  std::vector<results::SubtaskResult> subtasks = {
      make_subtask("s0", "e0", 0, Modality::object, true, 2.0, 4.0),   // spl 0.5
      make_subtask("s0", "e0", 1, Modality::description, false, 2.0, 5.0, results::ErrorCategory::memory_recall_failure),
      make_subtask("s0", "e1", 0, Modality::image, true, 3.0, 3.0),    // spl 1.0
      make_subtask("s0", "e1", 1, Modality::object, true, 2.0, 2.5),   // spl 0.8
      make_subtask("s0", "e1", 2, Modality::description, false, 2.0, 1.0),
  };
  subtasks[4].error_category = results::ErrorCategory::none;  // crashed, not analysed
  subtasks[4].crashed = true;
  subtasks[3].repeated_target = true;  // spl 0.8
  subtasks[1].repeated_target = true;  // failed
  results::EpisodeResult crashed = episode_of({subtasks[2], subtasks[3], subtasks[4]});
  crashed.crashed = true;
  const std::vector<results::EpisodeResult> episodes = {episode_of({subtasks[0], subtasks[1]}), crashed};
  const nlohmann::json j = results::to_json(
      results::summarise_run(subtasks, episodes, dataset::success_protocol("paper"), "paper", 12.0));

  CHECK(j.at("subtasks") == 5);
  CHECK(j.at("episodes") == 2);
  CHECK(j.at("successes") == 3);
  CHECK(j.at("success_rate").get<double>() == Approx(0.6));
  CHECK(j.at("spl").get<double>() == Approx(2.3 / 5));
  const nlohmann::json& m = j.at("per_modality");
  CHECK(m.at("object").at("count") == 2);
  CHECK(m.at("object").at("success_rate").get<double>() == Approx(1.0));
  CHECK(m.at("object").at("spl").get<double>() == Approx(0.65));
  CHECK(m.at("description").at("count") == 2);
  CHECK(m.at("description").at("success_rate").get<double>() == 0.0);
  CHECK(m.at("image").at("count") == 1);
  CHECK(m.at("image").at("spl").get<double>() == Approx(1.0));
  CHECK(j.at("per_target").at("repeated").at("count") == 2);
  CHECK(j.at("per_target").at("repeated").at("success_rate").get<double>() == Approx(0.5));
  CHECK(j.at("per_target").at("repeated").at("spl").get<double>() == Approx(0.4));
  CHECK(j.at("per_target").at("first").at("count") == 3);
  CHECK(j.at("per_target").at("first").at("success_rate").get<double>() == Approx(2.0 / 3));
  CHECK(j.at("per_target").at("first").at("spl").get<double>() == Approx(1.5 / 3));
  CHECK(j.at("episode_mean").at("success_rate").get<double>() == Approx((0.5 + 2.0 / 3) / 2));
  CHECK(j.at("episode_mean").at("spl").get<double>() == Approx((0.25 + 0.6) / 2));
  CHECK(j.at("vlm").at("calls") == 20);
  CHECK(j.at("vlm").at("tokens") == 5 * 1050);
  CHECK(j.at("vlm").at("retries") == 5);
  CHECK(j.at("failures") == 2);
  CHECK(j.at("error_categories").at("memory_recall_failure") == 1);
  CHECK(j.at("error_categories").at("unclassified") == 1);
  CHECK(j.at("error_categories").at("inefficient_exploration") == 0);
  CHECK(j.at("crashed_subtasks") == 1);
  CHECK(j.at("crashed_episodes") == 1);
  CHECK(j.at("wall_seconds") == 12.0);
  CHECK(j.at("profile") == "paper");
  CHECK(j.at("protocol").at("name") == "paper");
  CHECK(j.at("timing").at("subtasks_per_hour").get<double>() == Approx(5 * 3600.0 / 12.0));
}

TEST_CASE("run summary: results of another protocol are refused", "[results]") {
  // stopped 0.5 m away: a success at 1.0 m, a failure at 0.25 m
  const std::vector<results::SubtaskResult> subtasks = {make_subtask("s", "e", 0, Modality::object, true, 2.0, 2.0)};
  CHECK_THROWS_WITH(results::summarise_run(subtasks, {}, dataset::success_protocol("goat-official"), "p", 0.0),
                    Catch::Contains("under protocol goat-official"));
}

TEST_CASE("run summary: independent of the order of the lines", "[results]") {
  std::vector<results::SubtaskResult> subtasks;
  for (const auto& episode : make_episodes(3, 4)) subtasks.insert(subtasks.end(), episode.begin(), episode.end());
  const auto protocol = dataset::success_protocol("paper");
  const nlohmann::json in_order = results::to_json(results::summarise_run(subtasks, {}, protocol, "paper", 1.0));
  std::shuffle(subtasks.begin(), subtasks.end(), std::mt19937(3));
  CHECK(results::to_json(results::summarise_run(subtasks, {}, protocol, "paper", 1.0)).dump() == in_order.dump());
}

TEST_CASE("run summary: a run killed, resumed and finished equals an uninterrupted one", "[results]") {
  const TempDir dir;
  const auto episodes = make_episodes(3, 3);
  results::ResultStoreOptions fast;
  fast.sync_each_line = false;
  nlohmann::json whole;
  {
    results::ResultStore store(dir.path("whole"), results::OpenMode::create, fast);
    for (const auto& subtasks : episodes) {
      for (const results::SubtaskResult& s : subtasks) store.append_subtask(s);
      store.append_episode(episode_of(subtasks));
    }
    whole = summary_of(store, 100.0);
  }
  const std::string run = dir.path("resumed");
  {
    // the first session finishes episodes 0, 2, 4 and part of 5, then dies
    results::ResultStore store(run, results::OpenMode::create, fast);
    for (size_t e : {0, 2, 4}) {
      for (const results::SubtaskResult& s : episodes[e]) store.append_subtask(s);
      store.append_episode(episode_of(episodes[e]));
    }
    store.append_subtask(episodes[5][0]);
  }
  {
    std::ofstream(run + "/subtasks.jsonl", std::ios::app) << "{\"scene\": \"s1\", \"epis";  // torn
  }
  results::ResultStore store(run, results::OpenMode::resume, fast);
  for (size_t e = episodes.size(); e-- > 0;) {  // the rest, in another order
    if (store.episode_done(episode_of(episodes[e]).key)) continue;
    for (const results::SubtaskResult& s : episodes[e]) store.append_subtask(s);
    store.append_episode(episode_of(episodes[e]));
  }
  const nlohmann::json resumed = summary_of(store, 55.0);
  CHECK(resumed.at("wall_seconds") != whole.at("wall_seconds"));
  CHECK(results::comparable_summary(resumed) == results::comparable_summary(whole));
  CHECK(resumed.at("subtasks") == 27);
}

}  // namespace stegnav::test
