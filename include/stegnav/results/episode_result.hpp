#pragma once
// One finished episode as the result store writes it: a line of
// episodes.jsonl. An episode counts as done only once this line exists
// (docs/evaluation.md, "Resume and crash safety").
#include <string>
#include <tuple>

#include <nlohmann/json_fwd.hpp>

namespace stegnav::results {

// Names an episode across a run: episode ids repeat across scenes.
struct EpisodeKey {
  std::string scene;    // SubtaskRecord::scene_id
  std::string episode;  // SubtaskRecord::episode_id
  bool operator<(const EpisodeKey& o) const { return std::tie(scene, episode) < std::tie(o.scene, o.episode); }
  bool operator==(const EpisodeKey& o) const { return scene == o.scene && episode == o.episode; }
};

// Names a subtask across a run.
struct SubtaskKey {
  std::string scene;
  std::string episode;
  int index = 0;  // SubtaskRecord::subtask_index
  bool operator<(const SubtaskKey& o) const {
    return std::tie(scene, episode, index) < std::tie(o.scene, o.episode, o.index);
  }
  bool operator==(const SubtaskKey& o) const { return scene == o.scene && episode == o.episode && index == o.index; }
};

struct EpisodeResult {
  EpisodeKey key;
  int subtasks = 0;           // subtask lines this episode wrote to subtasks.jsonl
  int successes = 0;          // of those, successful under the run's protocol
  double mean_spl = 0.0;      // mean SPL over its subtasks, in [0, 1]
  double wall_seconds = 0.0;  // time the episode took (in seconds)
  bool crashed = false;       // the episode threw; `error` holds the message
  std::string error;          // "" unless crashed
};

// Keys: scene, episode, subtasks, successes, mean_spl, wall_seconds, crashed, error.
nlohmann::json to_json(const EpisodeResult& result);
// Throws stegnav::Error naming the missing or bad key.
EpisodeResult episode_result_from_json(const nlohmann::json& j);

}  // namespace stegnav::results
