// Kill and resume (issue 9, item 3b): `stegnav eval` killed with SIGKILL at
// ten (STEGNAV_KILLS) seeded random moments spread over an uninterrupted run's duration
// (placed on the killed run's own progress: see below),
// each kill followed by `stegnav eval ... --resume` (the next kill interrupts
// the resumed run), then resumed to completion: no subtask or episode may be
// lost or appear twice, and the final lines and summary must equal the
// uninterrupted run's (everything but the clock). The frontier baseline runs
// (no VLM: about 5 s for two episodes on an idle machine, where STEGNav with
// the offline reasoner takes about 25 s) on the two episodes of the shared
// tiny split (one house), on one thread, so that the time a resumed run needs
// is known in advance. Figures: docs/hardening.md, "Kill and resume".
#include <catch2/catch.hpp>

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/background_process.hpp"
#include "support/eval_runs.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

std::vector<std::string> eval_argv(const std::string& root, const std::string& out, bool resume) {
  std::vector<std::string> argv = {stegnav_binary(), "eval",      "--config",  "configs/default.json",
                                   "--scenes",       root + "/scenes", "--episodes", root + "/episodes",
                                   "--out",          out,         "--threads", "1",
                                   "--agent",        "frontier"};
  if (resume) argv.push_back("--resume");
  return argv;
}

// The whole lines (ending in '\n') of a results file that parse; a torn
// last line is what a kill mid-append leaves, and is left out.
std::vector<nlohmann::json> whole_jsonl_lines(const std::string& path) {
  const std::string text = read_text(path);
  std::vector<nlohmann::json> lines;
  size_t start = 0;
  for (size_t end = text.find('\n'); end != std::string::npos; start = end + 1, end = text.find('\n', start)) {
    nlohmann::json line = nlohmann::json::parse(text.substr(start, end - start), nullptr, false);
    if (!line.is_discarded()) lines.push_back(std::move(line));
  }
  return lines;
}

// in the one house: the shared tiny split's two episodes, so nothing is generated here
constexpr size_t kEpisodes = 2;

// Ten kills, or STEGNAV_KILLS (at least 3): scripts/sanitize.sh makes it
// four, since under ASan each resumed run takes some 40 s and the resume
// paths are the same at every kill (docs/hardening.md, "In CI").
int kill_count() {
  const char* text = std::getenv("STEGNAV_KILLS");
  if (text == nullptr || *text == '\0') return 10;
  const int kills = std::atoi(text);
  REQUIRE(kills >= 3);
  return kills;
}

}  // namespace

TEST_CASE("kill resume cli: ten kill -9 at random moments, each resumed, lose and duplicate nothing", "[cli][kill][long]") {
  const TempDir dir("stegnav-kill");
  make_tiny_split(dir.root(), kEpisodes);

  // the uninterrupted run, timed
  const std::string whole = dir.path("whole");
  double whole_seconds = 0.0;
  double whole_cpu_seconds = 0.0;
  {
    BackgroundProcess run(eval_argv(dir.root(), whole, false),
                          {source_dir(), dir.path("whole.out"), dir.path("whole.err"), {}});
    REQUIRE(run.wait() == 0);
    whole_seconds = run.elapsed_seconds();
    whole_cpu_seconds = run.cpu_seconds();
  }
  INFO(read_text(dir.path("whole.err")));
  REQUIRE(read_jsonl(whole + "/episodes.jsonl").size() == kEpisodes);
  const int total_subtasks = static_cast<int>(read_jsonl(whole + "/subtasks.jsonl").size());
  // How much CPU each episode took, in the order they ran (one thread), and
  // the rest (start, loading the scene, summary): the run's CPU time shared
  // out as its episodes' wall_seconds share its wall time.
  REQUIRE(whole_cpu_seconds > 0.0);
  const double cpu_per_wall = whole_cpu_seconds / whole_seconds;
  std::vector<std::pair<std::string, double>> episode_seconds;
  double start_seconds = whole_cpu_seconds;
  for (const nlohmann::json& line : read_jsonl(whole + "/episodes.jsonl")) {
    const double cpu = cpu_per_wall * line.at("wall_seconds").get<double>();
    episode_seconds.emplace_back(line.at("episode").get<std::string>(), cpu);
    start_seconds -= cpu;
  }

  // Each kill comes at a seeded fraction of the time the current run should
  // take: a resumed run redoes every episode not done, one after the other,
  // so that is the start plus those episodes' times in the uninterrupted
  // run. The fractions are one from each N-th of (0, 0.8) (N kills), in a seeded
  // order, so that the moments spread from the start (reading and rewriting
  // the files on --resume) to the appends after the last episode left.
  // Times are the killed run's CPU seconds (what the uninterrupted run
  // used), not the wall clock, so a machine whose load changes between the
  // runs does not move the moments. And a moment is placed on the run's own
  // progress: one inside the i-th episode left (i > 0) waits for the run to
  // finish the episode before it (its episodes.jsonl line), then for the
  // part of episode i before the moment.
  const int kills = kill_count();
  std::mt19937_64 random(91);
  std::vector<double> fractions;
  for (int i = 0; i < kills; ++i) {
    fractions.push_back(0.8 * (i + std::uniform_real_distribution<double>(0.0, 1.0)(random)) / kills);
  }
  std::shuffle(fractions.begin(), fractions.end(), random);

  const std::string out = dir.path("killed");
  int killed = 0;           // kills that found the run still going
  int episodes_before = 0;  // done episodes after the previous kill (never fewer later)
  double killed_seconds = 0.0;
  std::string log;
  for (size_t k = 0; k < fractions.size(); ++k) {
    std::set<std::string> done;
    for (const nlohmann::json& line : whole_jsonl_lines(out + "/episodes.jsonl")) done.insert(line.at("episode").get<std::string>());
    std::vector<double> left;  // the times of the episodes this run will redo, in order
    for (const auto& [episode, seconds] : episode_seconds) {
      if (done.count(episode) == 0) left.push_back(seconds);
    }
    double expected = start_seconds;
    for (double seconds : left) expected += seconds;
    // the moment: after `wait_episodes` of this run's episodes, `delay` more
    double moment = fractions[k] * expected;
    size_t wait_episodes = 0;
    double delay = moment;
    if (moment > start_seconds) {
      double t = moment - start_seconds;
      for (size_t i = 0; i < left.size() && t >= left[i]; ++i) {
        t -= left[i];
        wait_episodes = i + 1;
      }
      delay = wait_episodes == 0 ? moment : t;
    }
    const std::string err = dir.path("run" + std::to_string(k) + ".err");
    BackgroundProcess run(eval_argv(dir.root(), out, k > 0), {source_dir(), "", err, {}});
    const size_t episodes_at_start = done.size();
    while (wait_episodes > 0 && run.running() &&
           whole_jsonl_lines(out + "/episodes.jsonl").size() < episodes_at_start + wait_episodes) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    const double anchor = wait_episodes > 0 ? run.cpu_seconds() : 0.0;
    while (run.running() && run.cpu_seconds() < anchor + delay) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    const bool was_running = run.running();
    run.send_signal(SIGKILL);
    const int code = run.wait();
    killed_seconds += run.elapsed_seconds();
    INFO("run " << k << " after " << delay << " CPU s: exit " << code << "\n" << read_text(err));
    if (was_running && code == 128 + SIGKILL) {
      ++killed;
    } else {
      CHECK(code == 0);  // it had finished before the kill
    }
    const int episodes = static_cast<int>(whole_jsonl_lines(out + "/episodes.jsonl").size());
    CHECK(episodes >= episodes_before);
    episodes_before = episodes;
    char line[240];
    std::snprintf(line, sizeof(line),
                  "kill %zu at %.2f of the expected time (%.2f CPU s after %zu of its episodes): %s after %.2f s, "
                  "%d episodes and %d subtask lines\n",
                  k + 1, fractions[k], delay, wait_episodes, code == 128 + SIGKILL ? "killed" : "had finished",
                  run.elapsed_seconds(), episodes, static_cast<int>(whole_jsonl_lines(out + "/subtasks.jsonl").size()));
    log += line;
  }
  // then to completion; the subtasks of the episodes finished before it are
  // not timed again
  long subtasks_before_last = 0;
  for (const nlohmann::json& line : read_jsonl(out + "/episodes.jsonl")) {
    subtasks_before_last += line.at("subtasks").get<long>();
  }
  // a summary is there only when a run before the last one finished (its
  // kill came too late); the last then has nothing to run and keeps its clock
  const bool finished_before_last = std::filesystem::exists(out + "/summary.json");
  const nlohmann::json timing_before_last =
      finished_before_last ? nlohmann::json::parse(read_text(out + "/summary.json")).at("timing") : nlohmann::json();
  const auto started = std::chrono::steady_clock::now();
  const CommandResult last = stegnav_in_source("eval --config configs/default.json --scenes " +
                                               shell_quote(dir.path("scenes")) + " --episodes " +
                                               shell_quote(dir.path("episodes")) + " --out " + shell_quote(out) +
                                               " --threads 1 --agent frontier --resume");
  const double last_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  INFO(log << last.stderr_text);
  REQUIRE(last.exit_code == 0);
  CHECK(killed >= kills - 2);  // a run faster than expected may finish before its kill

  // each subtask and episode exactly once
  std::multiset<SubtaskKey> subtasks;
  for (const nlohmann::json& line : read_jsonl(out + "/subtasks.jsonl")) {
    subtasks.insert(subtask_key(line));
  }
  CHECK(subtasks.size() == static_cast<size_t>(total_subtasks));
  CHECK(std::set<SubtaskKey>(subtasks.begin(), subtasks.end()).size() == subtasks.size());
  std::multiset<std::pair<std::string, std::string>> episodes;
  for (const nlohmann::json& line : read_jsonl(out + "/episodes.jsonl")) {
    episodes.insert({line.at("scene").get<std::string>(), line.at("episode").get<std::string>()});
  }
  CHECK(episodes.size() == kEpisodes);
  CHECK(std::set<std::pair<std::string, std::string>>(episodes.begin(), episodes.end()).size() == kEpisodes);

  // and the same results as the uninterrupted run
  CHECK(lines_without_clock(out + "/subtasks.jsonl") == lines_without_clock(whole + "/subtasks.jsonl"));
  CHECK(lines_without_clock(out + "/episodes.jsonl") == lines_without_clock(whole + "/episodes.jsonl"));
  CHECK(comparable_summary(out) == comparable_summary(whole));
  // the rate of the last resume is over the subtasks it ran itself
  const nlohmann::json resumed_timing = nlohmann::json::parse(read_text(out + "/summary.json")).at("timing");
  const nlohmann::json whole_timing = nlohmann::json::parse(read_text(whole + "/summary.json")).at("timing");
  CHECK(whole_timing.at("timed_subtasks").get<long>() == total_subtasks);
  if (finished_before_last) {
    CHECK(resumed_timing == timing_before_last);
  } else {
    CHECK(resumed_timing.at("timed_subtasks").get<long>() == total_subtasks - subtasks_before_last);
  }
  // the manifest lists the resumes (not those killed before they rewrote it)
  const nlohmann::json manifest = nlohmann::json::parse(read_text(out + "/manifest.json"));
  CHECK(manifest.at("resumes").size() >= 1);
  CHECK(manifest.at("resumes").size() <= fractions.size());

  std::printf("kill and resume: %zu episodes, %d subtasks; uninterrupted run %.2f s, %.2f CPU s (start %.2f CPU s); "
              "%d of 10 kills interrupted a run (%.1f s of killed runs); last resume %.2f s; %zu resumes in the "
              "manifest\n%s",
              kEpisodes, total_subtasks, whole_seconds, whole_cpu_seconds, start_seconds, killed, killed_seconds,
              last_seconds,
              manifest.at("resumes").size(), log.c_str());
}

}  // namespace stegnav::test
