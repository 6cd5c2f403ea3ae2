#pragma once
// Progress of a long run on stderr: episodes and subtasks done/total,
// running SR and SPL, rate and ETA. On a terminal one line is redrawn in
// place (a bar); otherwise (a log file, Slurm) plain lines, at most one every
// `line_interval_s` plus the last. Thread-safe: episodes report from their threads.
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>

namespace stegnav::eval {

enum class ProgressStyle {
  automatic,  // bar when the stream is a terminal (isatty), lines otherwise
  bar,        // one line redrawn with '\r'
  lines,      // plain lines
  silent,     // nothing
};

struct ProgressConfig {
  ProgressStyle style = ProgressStyle::automatic;  // how to draw
  double line_interval_s = 10.0;  // least time between two plain lines (in seconds)
  double bar_interval_s = 0.2;    // least time between two redraws of the bar (in seconds)
  int bar_width_chars = 24;       // width of the bar itself (in characters)
};

// Counts so far; what format_progress() draws.
struct ProgressSnapshot {
  size_t episodes_done = 0, episodes_total = 0;
  size_t subtasks_done = 0, subtasks_total = 0;  // done includes those found on resume
  size_t subtasks_this_session = 0;              // done since this process started (the rate's count)
  size_t successes = 0;
  double spl_sum = 0.0;
  double elapsed_s = 0.0;                        // since the reporter was made (in seconds)

  double success_rate() const { return subtasks_done == 0 ? 0.0 : double(successes) / subtasks_done; }
  double spl() const { return subtasks_done == 0 ? 0.0 : spl_sum / subtasks_done; }
  double subtasks_per_hour() const { return elapsed_s > 0.0 ? subtasks_this_session * 3600.0 / elapsed_s : 0.0; }
  // seconds left at the current rate; negative when unknown (nothing done yet)
  double eta_s() const;
};

// "episodes 3/10  subtasks 21/70  SR 52.4%  SPL 31.0%  412 subtasks/h  ETA 0:07:08"
std::string format_progress(const ProgressSnapshot& snapshot);

class ProgressReporter {
 public:
  using Clock = std::function<double()>;  // seconds on a monotonic clock
  // `out` is written, never closed; `clock` defaults to std::chrono::steady_clock.
  ProgressReporter(size_t episodes_total, size_t subtasks_total, ProgressConfig config = {}, std::FILE* out = stderr,
                   Clock clock = {});

  // What a resumed run found already done (not counted in the rate).
  void add_resumed(size_t episodes, size_t subtasks, size_t successes, double spl_sum);
  void subtask_done(bool success, double spl);
  void episode_done();
  // Draws the final state (a last line; ends the bar with '\n').
  void finish();

  ProgressSnapshot snapshot() const;
  ProgressStyle style() const { return style_; }  // the resolved style (never automatic)

 private:
  void draw_locked(bool force);

  ProgressConfig config_;
  ProgressStyle style_;
  std::FILE* out_;
  Clock clock_;
  double start_s_ = 0.0;
  double last_draw_s_ = -1e300;
  mutable std::mutex mutex_;
  ProgressSnapshot counts_;
};

}  // namespace stegnav::eval
