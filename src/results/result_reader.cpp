#include "stegnav/results/result_reader.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"

namespace stegnav::results {
namespace {

std::string read_file_text(const std::string& path, bool* exists) {
  std::ifstream in(path, std::ios::binary);
  *exists = static_cast<bool>(in);
  if (!in) return "";
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(cat(path, ": read failed"));
  return text.str();
}

}  // namespace

JsonLines read_json_lines(const std::string& path) {
  bool exists = false;
  const std::string text = read_file_text(path, &exists);
  JsonLines out;
  size_t begin = 0;
  size_t line_number = 0;
  while (begin < text.size()) {
    ++line_number;
    const size_t end = text.find('\n', begin);
    const bool complete = end != std::string::npos;
    const std::string line = text.substr(begin, complete ? end - begin : std::string::npos);
    const bool last = !complete || end + 1 == text.size();
    begin = complete ? end + 1 : text.size();
    // a final line without its newline was cut by a kill mid-write
    if (!complete) {
      out.torn_tail = true;
      break;
    }
    nlohmann::json value;
    try {
      value = nlohmann::json::parse(line);
    } catch (const nlohmann::json::parse_error& e) {
      // the last line may be torn even with a newline (a partial write, then a newline from a later append)
      if (last) {
        out.torn_tail = true;
        break;
      }
      throw Error(cat(path, ":", line_number, ": not a JSON line (", e.what(), ")"));
    } catch (const nlohmann::json::out_of_range& e) {
      throw Error(cat(path, ":", line_number, ": not a JSON line (", e.what(), ")"));
    }
    out.lines.push_back(line);
    out.values.push_back(std::move(value));
  }
  return out;
}

std::string run_folder_name(const std::string& run_dir) {
  std::filesystem::path path(run_dir);
  if (path.filename().empty()) path = path.parent_path();
  return path.filename().string();
}

RunResults read_run_results(const std::string& run_dir) {
  const std::string subtasks_path = run_dir + "/" + kSubtasksFile;
  const std::string episodes_path = run_dir + "/" + kEpisodesFile;
  const JsonLines subtask_lines = read_json_lines(subtasks_path);
  const JsonLines episode_lines = read_json_lines(episodes_path);

  RunResults out;
  out.torn_subtask_line = subtask_lines.torn_tail;
  out.torn_episode_line = episode_lines.torn_tail;

  // parse every subtask line, grouped by episode
  std::vector<SubtaskResult> subtasks;
  std::map<EpisodeKey, int> lines_of_episode;
  for (size_t i = 0; i < subtask_lines.values.size(); ++i) {
    try {
      subtasks.push_back(subtask_result_from_json(subtask_lines.values[i]));
    } catch (const Error& e) {
      throw Error(cat(subtasks_path, ":", i + 1, ": ", e.what()));
    }
    const dataset::SubtaskRecord& r = subtasks.back().record;
    ++lines_of_episode[{r.scene_id, r.episode_id.str()}];
  }

  // an episode is done when its line exists and its subtask lines are all there
  std::set<EpisodeKey> done;
  std::set<EpisodeKey> partial;
  for (size_t i = 0; i < episode_lines.values.size(); ++i) {
    EpisodeResult episode;
    try {
      episode = episode_result_from_json(episode_lines.values[i]);
    } catch (const Error& e) {
      throw Error(cat(episodes_path, ":", i + 1, ": ", e.what()));
    }
    if (done.count(episode.key) > 0) {
      throw Error(cat(episodes_path, ":", i + 1, ": episode ", episode.key.episode, " of scene ", episode.key.scene,
                      " is recorded twice"));
    }
    const auto found = lines_of_episode.find(episode.key);
    const int lines = found == lines_of_episode.end() ? 0 : found->second;
    if (lines != episode.subtasks) {
      ++out.dropped_episode_lines;  // its subtask lines were lost: re-run it
      partial.insert(episode.key);
      continue;
    }
    done.insert(episode.key);
    out.episodes.push_back(episode);
    out.episode_lines.push_back(episode_lines.lines[i]);
  }

  std::set<SubtaskKey> seen;
  for (size_t i = 0; i < subtasks.size(); ++i) {
    const dataset::SubtaskRecord& r = subtasks[i].record;
    const EpisodeKey episode{r.scene_id, r.episode_id.str()};
    if (done.count(episode) == 0) {
      ++out.dropped_subtask_lines;
      partial.insert(episode);
      continue;
    }
    if (!seen.insert({r.scene_id, r.episode_id.str(), r.subtask_index}).second) {
      throw Error(cat(subtasks_path, ":", i + 1, ": subtask ", r.subtask_index, " of episode ", episode.episode,
                      " of scene ", episode.scene, " is recorded twice"));
    }
    out.subtasks.push_back(subtasks[i]);
    out.subtask_lines.push_back(subtask_lines.lines[i]);
  }
  out.partial_episodes.assign(partial.begin(), partial.end());
  return out;
}

}  // namespace stegnav::results
