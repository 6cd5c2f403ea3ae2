#pragma once
// A run folder's crash-safe result store: subtasks.jsonl and episodes.jsonl.
//
// Every finished subtask is one line appended to subtasks.jsonl with a single
// write() and synced to disk before append_subtask() returns; an episode's
// line goes to episodes.jsonl after all its subtask lines. So a kill -9
// leaves at worst one torn last line, and an episode is done exactly when
// its episodes.jsonl line exists.
//
// Opening with OpenMode::resume reads what is there (the rules of
// result_reader.hpp) and, when something must go, rewrites each file with
// only the lines kept (a temporary file, synced, renamed over the old one,
// so a kill during the rewrite leaves the old or the new file, never a mix):
// the torn last line, and every subtask line of an episode that has no
// episodes.jsonl line. The runner then skips finished_episodes() and re-runs
// the rest from their first subtask, so no subtask is lost or written twice.
//
// Appends are thread-safe (episodes run in parallel threads). A failed write
// (full disk, unwritable folder) throws stegnav::Error naming the file; the
// file is cut back to its last complete line, so nothing written before is lost.
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "stegnav/results/episode_result.hpp"
#include "stegnav/results/result_reader.hpp"
#include "stegnav/results/subtask_result.hpp"

namespace stegnav::results {

enum class OpenMode {
  create,  // a new run: the folder is created; results already in it are an error
  resume,  // carry on: keep the finished episodes, drop torn and partial lines
};

struct ResultStoreOptions {
  bool sync_each_line = true;  // fsync after every appended line (survives a power cut, not only a kill)
};

// What opening found and dropped (all zero for a new run).
struct ResumeReport {
  size_t finished_episodes = 0;       // episodes kept
  size_t finished_subtasks = 0;       // subtask lines kept
  bool dropped_torn_subtask_line = false;
  bool dropped_torn_episode_line = false;
  size_t dropped_subtask_lines = 0;   // lines of partly written episodes
  size_t dropped_episode_lines = 0;   // episode lines whose subtask lines were incomplete
  std::vector<EpisodeKey> partial_episodes;  // to re-run from their first subtask
};

class ResultStore {
 public:
  // Throws stegnav::Error naming the folder or file when it cannot be created,
  // read or opened for appending.
  ResultStore(std::string run_dir, OpenMode mode, ResultStoreOptions options = {});
  ~ResultStore();
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;

  // One line to subtasks.jsonl. Throws for a subtask already recorded or of
  // an episode already done, and on a failed write.
  void append_subtask(const SubtaskResult& result);
  // One line to episodes.jsonl; its `subtasks` must equal the subtask lines
  // appended for that episode (else stegnav::Error: the line is not written).
  void append_episode(const EpisodeResult& result);

  bool episode_done(const EpisodeKey& episode) const;
  std::set<EpisodeKey> finished_episodes() const;
  // Every subtask in subtasks.jsonl: of done episodes, and those appended since opening.
  std::set<SubtaskKey> finished_subtasks() const;
  // Copies, in the order written.
  std::vector<SubtaskResult> subtasks() const;
  std::vector<EpisodeResult> episodes() const;

  const ResumeReport& resume_report() const { return report_; }
  const std::string& run_dir() const { return run_dir_; }
  std::string subtasks_path() const { return run_dir_ + "/" + kSubtasksFile; }
  std::string episodes_path() const { return run_dir_ + "/" + kEpisodesFile; }

 private:
  void append_line(int fd, const std::string& path, const std::string& line);

  std::string run_dir_;
  ResultStoreOptions options_;
  ResumeReport report_;
  int subtasks_fd_ = -1;
  int episodes_fd_ = -1;
  mutable std::mutex mutex_;  // guards everything below and the two files
  std::vector<SubtaskResult> subtasks_;
  std::vector<EpisodeResult> episodes_;
  std::set<SubtaskKey> subtask_keys_;
  std::set<EpisodeKey> done_;
};

}  // namespace stegnav::results
