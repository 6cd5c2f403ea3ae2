#include <catch2/catch.hpp>

#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "stegnav/eval/progress.hpp"

namespace stegnav::test {
namespace {

std::string contents(std::FILE* file) {
  std::fflush(file);
  std::rewind(file);
  std::string text;
  char chunk[512];
  size_t n = 0;
  while ((n = std::fread(chunk, 1, sizeof(chunk), file)) > 0) text.append(chunk, n);
  return text;
}

size_t count_of(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("progress: the line shows counts, SR, SPL, rate and ETA", "[eval]") {
  eval::ProgressSnapshot s;
  s.episodes_done = 3;
  s.episodes_total = 10;
  s.subtasks_done = 20;
  s.subtasks_total = 70;
  s.subtasks_this_session = 10;
  s.successes = 10;
  s.spl_sum = 6.0;
  s.elapsed_s = 100.0;  // 10 subtasks in 100 s: 360/h, 50 left = 500 s
  CHECK(eval::format_progress(s) == "episodes 3/10  subtasks 20/70  SR 50.0%  SPL 30.0%  360 subtasks/h  ETA 0:08:20");
  s.subtasks_this_session = 0;
  CHECK_THAT(eval::format_progress(s), Catch::EndsWith("ETA ?"));
}

TEST_CASE("progress: plain lines at most one an interval, plus the last", "[eval]") {
  std::FILE* file = std::tmpfile();
  REQUIRE(file != nullptr);
  double now = 0.0;
  eval::ProgressConfig config;
  config.line_interval_s = 10.0;
  eval::ProgressReporter progress(2, 40, config, file, [&] { return now; });
  CHECK(progress.style() == eval::ProgressStyle::lines);  // a file is no terminal
  progress.add_resumed(1, 20, 10, 5.0);
  for (int i = 0; i < 20; ++i) {
    now += 1.0;  // a subtask a second: 20 s, so lines at 1 s and 11 s
    progress.subtask_done(i % 2 == 0, 0.5);
  }
  progress.episode_done();
  progress.finish();
  const std::string text = contents(file);
  std::fclose(file);
  CHECK(count_of(text, "progress: ") == 3);
  CHECK_THAT(text, Catch::EndsWith("progress: episodes 2/2  subtasks 40/40  SR 50.0%  SPL 37.5%  3600 subtasks/h  ETA 0:00:00\n"));
  CHECK(count_of(text, "\r") == 0);
}

TEST_CASE("progress: the bar is redrawn in place and thread-safe", "[eval]") {
  std::FILE* file = std::tmpfile();
  REQUIRE(file != nullptr);
  eval::ProgressConfig config;
  config.style = eval::ProgressStyle::bar;
  config.bar_interval_s = 0.0;
  config.bar_width_chars = 10;
  eval::ProgressReporter progress(4, 400, config, file);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < 100; ++i) progress.subtask_done(true, 1.0);
      progress.episode_done();
    });
  }
  for (std::thread& thread : threads) thread.join();
  progress.finish();
  CHECK(progress.snapshot().subtasks_done == 400);
  CHECK(progress.snapshot().episodes_done == 4);
  const std::string text = contents(file);
  std::fclose(file);
  CHECK(count_of(text, "\r[") == 405);  // every report and the final draw
  CHECK(count_of(text, "\n") == 1);
  CHECK_THAT(text, Catch::Contains("\r[##########] 100%  episodes 4/4  subtasks 400/400  SR 100.0%  SPL 100.0%"));
}

}  // namespace stegnav::test
