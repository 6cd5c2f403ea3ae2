#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "results/result_fixtures.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/results/result_store.hpp"
#include "support/eval_runs.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

size_t line_count(const std::string& path) {
  const std::string text = read_text(path);
  return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
}

void append_raw(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::app);
  out << text;
}

// writes whole episodes: their subtasks, then their episode line
void write_episodes(results::ResultStore* store, const std::vector<std::vector<results::SubtaskResult>>& episodes) {
  for (const auto& subtasks : episodes) {
    for (const results::SubtaskResult& s : subtasks) store->append_subtask(s);
    store->append_episode(episode_of(subtasks));
  }
}

}  // namespace

TEST_CASE("result store: lines are on disk as soon as append returns", "[results]") {
  const TempDir dir;
  const auto episodes = make_episodes(1, 2);
  results::ResultStore store(dir.path("run"), results::OpenMode::create);
  store.append_subtask(episodes[0][0]);
  CHECK(line_count(store.subtasks_path()) == 1);
  store.append_subtask(episodes[0][1]);
  store.append_subtask(episodes[0][2]);
  CHECK(line_count(store.subtasks_path()) == 3);
  CHECK(line_count(store.episodes_path()) == 0);
  store.append_episode(episode_of(episodes[0]));
  CHECK(line_count(store.episodes_path()) == 1);
  CHECK(store.episode_done({"s0", "e0"}));
  CHECK_FALSE(store.episode_done({"s0", "e1"}));
  // the same subtask twice, or an episode line that does not match its lines
  CHECK_THROWS_WITH(store.append_subtask(episodes[0][0]), Catch::Contains("already done"));
  store.append_subtask(episodes[1][0]);
  CHECK_THROWS_WITH(store.append_subtask(episodes[1][0]), Catch::Contains("already recorded"));
  CHECK_THROWS_WITH(store.append_episode(episode_of(episodes[1])), Catch::Contains("says 3 subtasks but 1"));
}

TEST_CASE("result store: a new run refuses a folder that holds results", "[results]") {
  const TempDir dir;
  { results::ResultStore store(dir.path("run"), results::OpenMode::create); write_episodes(&store, make_episodes(1, 1)); }
  CHECK_THROWS_WITH(results::ResultStore(dir.path("run"), results::OpenMode::create),
                    Catch::Contains("subtasks.jsonl: the run folder already holds results"));
}

TEST_CASE("result store: resume drops a torn last line and keeps the finished keys", "[results]") {
  const TempDir dir;
  const std::string run = dir.path("run");
  const auto episodes = make_episodes(2, 2);  // 4 episodes, 12 subtasks
  {
    results::ResultStore store(run, results::OpenMode::create);
    write_episodes(&store, {episodes[0], episodes[1], episodes[2]});
  }
  // a kill -9 in the middle of writing a subtask line of the fourth episode
  const std::string torn = results::to_json(episodes[3][0]).dump().substr(0, 40);
  append_raw(run + "/subtasks.jsonl", torn);
  const std::string before = read_text(run + "/subtasks.jsonl");

  results::ResultStore store(run, results::OpenMode::resume);
  const results::ResumeReport& report = store.resume_report();
  CHECK(report.dropped_torn_subtask_line);
  CHECK_FALSE(report.dropped_torn_episode_line);
  CHECK(report.finished_episodes == 3);
  CHECK(report.finished_subtasks == 9);
  CHECK(store.finished_episodes() == std::set<results::EpisodeKey>{{"s0", "e0"}, {"s0", "e1"}, {"s1", "e0"}});
  std::set<results::SubtaskKey> keys;
  for (const char* scene_episode : {"s0/e0", "s0/e1", "s1/e0"}) {
    const std::string text = scene_episode;
    for (int i = 0; i < 3; ++i) keys.insert({text.substr(0, 2), text.substr(3), i});
  }
  CHECK(store.finished_subtasks() == keys);
  // the file was cut back to its last complete line
  const std::string after = read_text(run + "/subtasks.jsonl");
  CHECK(after == before.substr(0, before.size() - torn.size()));
  CHECK(after.back() == '\n');
  // and carries on
  write_episodes(&store, {episodes[3]});
  CHECK(line_count(run + "/subtasks.jsonl") == 12);
  CHECK(line_count(run + "/episodes.jsonl") == 4);
}

TEST_CASE("result store: resume drops the lines of a partly written episode", "[results]") {
  const TempDir dir;
  const std::string run = dir.path("run");
  const auto episodes = make_episodes(1, 3);
  {
    results::ResultStore store(run, results::OpenMode::create);
    write_episodes(&store, {episodes[0]});
    store.append_subtask(episodes[1][0]);  // episode e1 killed after two of its three subtasks
    store.append_subtask(episodes[1][1]);
    write_episodes(&store, {episodes[2]});  // a parallel thread finished e2
  }
  {
    results::ResultStore store(run, results::OpenMode::resume);
    CHECK(store.resume_report().dropped_subtask_lines == 2);
    CHECK(store.resume_report().partial_episodes == std::vector<results::EpisodeKey>{{"s0", "e1"}});
    CHECK(store.finished_episodes() == std::set<results::EpisodeKey>{{"s0", "e0"}, {"s0", "e2"}});
    CHECK(line_count(run + "/subtasks.jsonl") == 6);
    CHECK(store.finished_subtasks().count({"s0", "e1", 0}) == 0);
    // the runner re-runs e1 from its first subtask: nothing is duplicated
    write_episodes(&store, {episodes[1]});
  }
  results::ResultStore store(run, results::OpenMode::resume);
  CHECK(store.resume_report().dropped_subtask_lines == 0);
  CHECK(store.subtasks().size() == 9);
  CHECK(store.finished_subtasks().size() == 9);
  CHECK_FALSE(std::filesystem::exists(run + "/subtasks.jsonl.tmp"));
}

TEST_CASE("result store: an episode line without all its subtask lines is re-run", "[results]") {
  const TempDir dir;
  const std::string run = dir.path("run");
  const auto episodes = make_episodes(1, 2);
  { results::ResultStore store(run, results::OpenMode::create); write_episodes(&store, episodes); }
  // lose e1's last subtask line (as a power cut without fsync could)
  std::string text = read_text(run + "/subtasks.jsonl");
  text = text.substr(0, text.rfind('\n', text.size() - 2) + 1);
  std::ofstream(run + "/subtasks.jsonl", std::ios::binary | std::ios::trunc) << text;
  results::ResultStore store(run, results::OpenMode::resume);
  CHECK(store.resume_report().dropped_episode_lines == 1);
  CHECK(store.resume_report().dropped_subtask_lines == 2);
  CHECK(store.finished_episodes() == std::set<results::EpisodeKey>{{"s0", "e0"}});
  CHECK(line_count(run + "/episodes.jsonl") == 1);
  CHECK(line_count(run + "/subtasks.jsonl") == 3);
}

TEST_CASE("result store: a corrupt line before the last is an error naming file and line", "[results]") {
  const TempDir dir;
  const std::string run = dir.path("run");
  { results::ResultStore store(run, results::OpenMode::create); write_episodes(&store, make_episodes(1, 1)); }
  std::string text = read_text(run + "/subtasks.jsonl");
  text.replace(text.find('\n') + 1, 1, "#");
  std::ofstream(run + "/subtasks.jsonl", std::ios::binary | std::ios::trunc) << text;
  CHECK_THROWS_WITH(results::ResultStore(run, results::OpenMode::resume),
                    Catch::Contains("subtasks.jsonl:2: not a JSON line"));
}

TEST_CASE("result store: parallel appends from four threads give exactly the lines written", "[results]") {
  const TempDir dir;
  const std::string run = dir.path("run");
  const auto episodes = make_episodes(4, 10);  // 40 episodes, 120 subtasks
  {
    results::ResultStoreOptions options;
    options.sync_each_line = false;
    results::ResultStore store(run, results::OpenMode::create, options);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
      threads.emplace_back([&, t] {
        for (size_t e = t; e < episodes.size(); e += 4) write_episodes(&store, {episodes[e]});
      });
    }
    for (std::thread& thread : threads) thread.join();
  }
  const results::RunResults results = results::read_run_results(run);
  CHECK(results.subtasks.size() == 120);
  CHECK(results.episodes.size() == 40);
  CHECK_FALSE(results.subtasks_need_rewrite());
  CHECK_FALSE(results.episodes_need_rewrite());
  std::set<std::string> written, read;
  for (const auto& subtasks : episodes) {
    for (const results::SubtaskResult& s : subtasks) written.insert(results::to_json(s).dump());
  }
  for (const std::string& line : results.subtask_lines) read.insert(line);
  CHECK(read == written);
}

TEST_CASE("result store: an unwritable folder is an error naming the path", "[results]") {
  const TempDir dir;
  std::ofstream(dir.path("file")) << "x";
  const std::string run = dir.path("file") + "/run";
  CHECK_THROWS_WITH(results::ResultStore(run, results::OpenMode::create), Catch::Contains(run + ": cannot create"));
}

TEST_CASE("result store: a full disk is an error naming the file and the store stays consistent", "[results]") {
  const TempDir dir;
  const std::string run = dir.path("run");
  std::filesystem::create_directories(run);
  std::filesystem::create_symlink("/dev/full", run + "/subtasks.jsonl");
  results::ResultStore store(run, results::OpenMode::create);
  const auto episodes = make_episodes(1, 1);
  CHECK_THROWS_WITH(store.append_subtask(episodes[0][0]),
                    Catch::Contains(run + "/subtasks.jsonl: write failed: No space left on device"));
  CHECK(store.finished_subtasks().empty());
  CHECK(store.subtasks().empty());
}

}  // namespace stegnav::test
