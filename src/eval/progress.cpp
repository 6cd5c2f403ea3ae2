#include "stegnav/eval/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "stegnav/core/error.hpp"

namespace stegnav::eval {
namespace {

std::string clock_text(double seconds) {
  const long long s = static_cast<long long>(std::llround(seconds));
  char text[32];
  std::snprintf(text, sizeof(text), "%lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

double ProgressSnapshot::eta_s() const {
  if (subtasks_this_session == 0 || elapsed_s <= 0.0) return -1.0;
  const size_t left = subtasks_total > subtasks_done ? subtasks_total - subtasks_done : 0;
  return left * elapsed_s / subtasks_this_session;
}

std::string format_progress(const ProgressSnapshot& s) {
  const double eta = s.eta_s();
  char text[256];
  std::snprintf(text, sizeof(text), "episodes %zu/%zu  subtasks %zu/%zu  SR %.1f%%  SPL %.1f%%  %.0f subtasks/h  ETA %s",
                s.episodes_done, s.episodes_total, s.subtasks_done, s.subtasks_total, 100.0 * s.success_rate(),
                100.0 * s.spl(), s.subtasks_per_hour(), eta < 0.0 ? "?" : clock_text(eta).c_str());
  return text;
}

ProgressReporter::ProgressReporter(size_t episodes_total, size_t subtasks_total, ProgressConfig config,
                                   std::FILE* out, Clock clock)
    : config_(config), style_(config.style), out_(out), clock_(clock ? std::move(clock) : Clock(steady_seconds)) {
  STEGNAV_CHECK(out_ != nullptr, "progress needs a stream");
  if (style_ == ProgressStyle::automatic) {
    style_ = ::isatty(::fileno(out_)) ? ProgressStyle::bar : ProgressStyle::lines;
  }
  start_s_ = clock_();
  counts_.episodes_total = episodes_total;
  counts_.subtasks_total = subtasks_total;
}

void ProgressReporter::add_resumed(size_t episodes, size_t subtasks, size_t successes, double spl_sum) {
  std::lock_guard<std::mutex> lock(mutex_);
  counts_.episodes_done += episodes;
  counts_.subtasks_done += subtasks;
  counts_.successes += successes;
  counts_.spl_sum += spl_sum;
}

void ProgressReporter::subtask_done(bool success, double spl) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++counts_.subtasks_done;
  ++counts_.subtasks_this_session;
  counts_.successes += success;
  counts_.spl_sum += spl;
  draw_locked(false);
}

void ProgressReporter::episode_done() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++counts_.episodes_done;
  draw_locked(false);
}

void ProgressReporter::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  draw_locked(true);
  if (style_ == ProgressStyle::bar) std::fputc('\n', out_);
  std::fflush(out_);
}

ProgressSnapshot ProgressReporter::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  ProgressSnapshot s = counts_;
  s.elapsed_s = clock_() - start_s_;
  return s;
}

void ProgressReporter::draw_locked(bool force) {
  if (style_ == ProgressStyle::silent) return;
  const double now = clock_();
  const double interval = style_ == ProgressStyle::bar ? config_.bar_interval_s : config_.line_interval_s;
  if (!force && now - last_draw_s_ < interval) return;
  last_draw_s_ = now;
  ProgressSnapshot s = counts_;
  s.elapsed_s = now - start_s_;
  if (style_ == ProgressStyle::lines) {
    std::fprintf(out_, "progress: %s\n", format_progress(s).c_str());
  } else {
    const double done = s.subtasks_total == 0 ? 1.0 : double(s.subtasks_done) / s.subtasks_total;
    const int filled = static_cast<int>(std::lround(std::min(1.0, done) * config_.bar_width_chars));
    const std::string bar = std::string(filled, '#') + std::string(config_.bar_width_chars - filled, '.');
    // "\033[K" clears what a longer earlier line left on the right
    std::fprintf(out_, "\r[%s] %3.0f%%  %s\033[K", bar.c_str(), 100.0 * std::min(1.0, done), format_progress(s).c_str());
  }
  std::fflush(out_);
}

}  // namespace stegnav::eval
