#pragma once
// Reading a run folder's result lines (subtasks.jsonl, episodes.jsonl)
// without changing them. The rules a resumed run and every reader share:
//  - a last line without its '\n' (or that does not parse) is a torn write
//    from a kill mid-append: it is dropped;
//  - a bad line anywhere else is a stegnav::Error naming the file and line;
//  - an episode is done only when its episodes.jsonl line exists and the
//    number of its subtask lines equals that line's `subtasks`; the subtask
//    lines of an episode that is not done are dropped (the runner re-runs it);
//  - the same subtask or episode twice is a stegnav::Error.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/results/episode_result.hpp"
#include "stegnav/results/subtask_result.hpp"

namespace stegnav::results {

constexpr const char* kSubtasksFile = "subtasks.jsonl";
constexpr const char* kEpisodesFile = "episodes.jsonl";

// The complete lines of a JSON-lines file.
struct JsonLines {
  std::vector<std::string> lines;     // each complete line, without its '\n', in file order
  std::vector<nlohmann::json> values; // the same, parsed
  bool torn_tail = false;             // the file ended in an incomplete line (dropped)
};
// A missing file reads as empty; throws naming path:line for a bad line
// before the last.
JsonLines read_json_lines(const std::string& path);

struct RunResults {
  std::vector<SubtaskResult> subtasks;  // lines of done episodes, in file order
  std::vector<EpisodeResult> episodes;  // done episodes, in file order
  std::vector<std::string> subtask_lines;  // the text of those lines (what a rewrite keeps)
  std::vector<std::string> episode_lines;
  bool torn_subtask_line = false;        // subtasks.jsonl ended in a torn line
  bool torn_episode_line = false;        // episodes.jsonl ended in a torn line
  size_t dropped_subtask_lines = 0;      // complete lines of episodes that are not done
  size_t dropped_episode_lines = 0;      // episode lines whose subtask count did not match
  std::vector<EpisodeKey> partial_episodes;  // episodes whose lines were dropped, sorted

  // True when the files hold anything beyond what is kept.
  bool subtasks_need_rewrite() const { return torn_subtask_line || dropped_subtask_lines > 0; }
  bool episodes_need_rewrite() const { return torn_episode_line || dropped_episode_lines > 0; }
};

RunResults read_run_results(const std::string& run_dir);

// The last component of a run folder's path, a trailing '/' ignored ("runs/full/" -> "full").
std::string run_folder_name(const std::string& run_dir);

}  // namespace stegnav::results
