#include "stegnav/results/result_store.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "stegnav/core/error.hpp"
#include "stegnav/core/log.hpp"

namespace stegnav::results {
namespace {

std::string system_error() { return std::strerror(errno); }

// Writes all of `text` to fd; false (errno set) on failure.
bool write_all(int fd, const std::string& text) {
  size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    done += static_cast<size_t>(n);
  }
  return true;
}

// Replaces `path` by exactly these lines: temporary file, fsync, rename.
void rewrite_lines(const std::string& path, const std::vector<std::string>& lines) {
  const std::string temporary = path + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(cat(temporary, ": cannot open for writing: ", system_error()));
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  const bool ok = write_all(fd, text) && ::fsync(fd) == 0;
  const std::string error = ok ? "" : system_error();
  ::close(fd);
  if (!ok) {
    ::unlink(temporary.c_str());
    throw Error(cat(temporary, ": write failed: ", error, " (", path, " is unchanged)"));
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    throw Error(cat(path, ": cannot replace with ", temporary, ": ", system_error()));
  }
}

int open_for_append(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(cat(path, ": cannot open for appending: ", system_error()));
  return fd;
}

bool has_content(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec) && std::filesystem::is_regular_file(path, ec) &&
         std::filesystem::file_size(path, ec) > 0;
}

}  // namespace

ResultStore::ResultStore(std::string run_dir, OpenMode mode, ResultStoreOptions options)
    : run_dir_(std::move(run_dir)), options_(options) {
  std::error_code ec;
  std::filesystem::create_directories(run_dir_, ec);
  if (ec || !std::filesystem::is_directory(run_dir_)) {
    throw Error(cat(run_dir_, ": cannot create the run folder: ", ec ? ec.message() : "not a directory"));
  }
  if (mode == OpenMode::create) {
    for (const std::string& path : {subtasks_path(), episodes_path()}) {
      if (has_content(path)) {
        throw Error(cat(path, ": the run folder already holds results; resume it (--resume) or choose another --out"));
      }
    }
  } else {
    const RunResults found = read_run_results(run_dir_);
    if (found.subtasks_need_rewrite()) rewrite_lines(subtasks_path(), found.subtask_lines);
    if (found.episodes_need_rewrite()) rewrite_lines(episodes_path(), found.episode_lines);
    subtasks_ = found.subtasks;
    episodes_ = found.episodes;
    for (const SubtaskResult& s : subtasks_) {
      subtask_keys_.insert({s.record.scene_id, s.record.episode_id.str(), s.record.subtask_index});
    }
    for (const EpisodeResult& e : episodes_) done_.insert(e.key);
    report_.finished_episodes = episodes_.size();
    report_.finished_subtasks = subtasks_.size();
    report_.dropped_torn_subtask_line = found.torn_subtask_line;
    report_.dropped_torn_episode_line = found.torn_episode_line;
    report_.dropped_subtask_lines = found.dropped_subtask_lines;
    report_.dropped_episode_lines = found.dropped_episode_lines;
    report_.partial_episodes = found.partial_episodes;
    if (found.subtasks_need_rewrite() || found.episodes_need_rewrite()) {
      log_warn(run_dir_, ": resume dropped ", found.torn_subtask_line + found.torn_episode_line, " torn line(s), ",
               found.dropped_subtask_lines, " subtask line(s) of ", found.partial_episodes.size(),
               " partly written episode(s) and ", found.dropped_episode_lines, " incomplete episode line(s)");
    }
  }
  subtasks_fd_ = open_for_append(subtasks_path());
  try {
    episodes_fd_ = open_for_append(episodes_path());
  } catch (...) {
    ::close(subtasks_fd_);
    throw;
  }
}

ResultStore::~ResultStore() {
  if (subtasks_fd_ >= 0) ::close(subtasks_fd_);
  if (episodes_fd_ >= 0) ::close(episodes_fd_);
}

void ResultStore::append_line(int fd, const std::string& path, const std::string& line) {
  // remember where the file ended, to cut a partial write back off
  struct stat before {};
  const bool sized = ::fstat(fd, &before) == 0;
  const std::string text = line + "\n";
  if (!write_all(fd, text) || (options_.sync_each_line && ::fsync(fd) != 0 && errno != EINVAL)) {
    const std::string error = system_error();
    if (sized && S_ISREG(before.st_mode)) {
      if (::ftruncate(fd, before.st_size) != 0) {
        log_warn(path, ": could not cut a partial line back off: ", system_error());
      }
    }
    throw Error(cat(path, ": write failed: ", error, " (earlier lines are kept)"));
  }
}

void ResultStore::append_subtask(const SubtaskResult& result) {
  const dataset::SubtaskRecord& r = result.record;
  const SubtaskKey key{r.scene_id, r.episode_id.str(), r.subtask_index};
  const std::string line = to_json(result).dump();
  std::lock_guard<std::mutex> lock(mutex_);
  if (done_.count({key.scene, key.episode}) > 0) {
    throw Error(cat(subtasks_path(), ": episode ", key.episode, " of scene ", key.scene,
                    " is already done; subtask ", key.index, " cannot be added"));
  }
  if (subtask_keys_.count(key) > 0) {
    throw Error(cat(subtasks_path(), ": subtask ", key.index, " of episode ", key.episode, " of scene ", key.scene,
                    " is already recorded"));
  }
  append_line(subtasks_fd_, subtasks_path(), line);
  subtask_keys_.insert(key);
  subtasks_.push_back(result);
}

void ResultStore::append_episode(const EpisodeResult& result) {
  const std::string line = to_json(result).dump();
  std::lock_guard<std::mutex> lock(mutex_);
  if (done_.count(result.key) > 0) {
    throw Error(cat(episodes_path(), ": episode ", result.key.episode, " of scene ", result.key.scene,
                    " is already recorded"));
  }
  int lines = 0;
  for (const SubtaskResult& s : subtasks_) {
    lines += s.record.scene_id == result.key.scene && s.record.episode_id.str() == result.key.episode;
  }
  if (lines != result.subtasks) {
    throw Error(cat(episodes_path(), ": episode ", result.key.episode, " of scene ", result.key.scene, " says ",
                    result.subtasks, " subtasks but ", lines, " subtask lines were written"));
  }
  append_line(episodes_fd_, episodes_path(), line);
  done_.insert(result.key);
  episodes_.push_back(result);
}

bool ResultStore::episode_done(const EpisodeKey& episode) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_.count(episode) > 0;
}

std::set<EpisodeKey> ResultStore::finished_episodes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return done_;
}

std::set<SubtaskKey> ResultStore::finished_subtasks() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return subtask_keys_;
}

std::vector<SubtaskResult> ResultStore::subtasks() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return subtasks_;
}

std::vector<EpisodeResult> ResultStore::episodes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return episodes_;
}

}  // namespace stegnav::results
