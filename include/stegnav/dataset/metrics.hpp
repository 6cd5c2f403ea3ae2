#pragma once
// GOAT-Bench's metrics, per subtask: success, and
//   SPL = S * d0 / max(d0, L)
// with d0 the geodesic from where the subtask starts to the nearest view
// point of any accepted instance and L the length actually walked in it.
// A subtask succeeds when the agent calls subtask_stop (stop for ObjectNav)
// within the protocol's step budget at a geodesic distance of at most
// success_distance_m from one of those view points.
//
// Protocols (the name is written into every result):
//   paper          1.0 m  (the GOAT paper's setting)
//   goat-official  0.25 m (GOAT-Bench's own config)
//   objectnav      0.1 m  and 500 steps (HM3D ObjectNav's config)
// Every protocol allows 500 actions a subtask.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/dataset/goat_episode.hpp"

namespace stegnav::dataset {

struct SuccessProtocol {
  std::string name;                 // "paper", "goat-official" or "objectnav"
  double success_distance_m = 1.0;  // geodesic to the nearest view point (in metres)
  int max_steps = 500;              // actions a subtask may take, stop included
};

// Throws stegnav::Error listing the known names for another one.
SuccessProtocol success_protocol(const std::string& name);
std::vector<std::string> success_protocol_names();
nlohmann::json to_json(const SuccessProtocol& protocol);

// What happened in one subtask (the evaluator fills it in).
struct SubtaskRecord {
  std::string scene_id;  // with episode_id, names the episode (ids repeat across scenes)
  EpisodeId episode_id;
  int subtask_index = 0;
  Modality modality = Modality::object;
  double d0_m = 0.0;             // geodesic start -> nearest view point (in metres), > 0
  double path_length_m = 0.0;    // distance walked in the subtask (in metres)
  double stop_distance_m = 0.0;  // geodesic from where it stopped to the nearest view point; inf if unreachable
  int steps = 0;                 // actions taken in the subtask, stop included
  bool called_stop = false;      // ended by subtask_stop (or stop), not by the step budget
};

struct SubtaskScore {
  bool success = false;
  double spl = 0.0;
};

// S * d0 / max(d0, L); d0 must be positive.
double spl(bool success, double d0_m, double path_length_m);
SubtaskScore score_subtask(const SubtaskRecord& record, const SuccessProtocol& protocol);

struct MeanScores {
  size_t count = 0;           // subtasks (or episodes) averaged
  double success_rate = 0.0;  // SR, in [0, 1]
  double spl = 0.0;           // mean SPL, in [0, 1]
};

struct MetricsSummary {
  SuccessProtocol protocol;
  MeanScores subtask_mean;                 // SR and SPL as means over all subtasks
  std::map<Modality, MeanScores> per_modality;  // the same over each modality's subtasks
  MeanScores episode_mean;                 // GOAT-Bench style: per-episode means, averaged over episodes
  size_t episodes = 0;
};

MetricsSummary summarise(const std::vector<SubtaskRecord>& records, const SuccessProtocol& protocol);
// Labelled: "subtask_mean", "per_modality", "episode_mean" (with a "definition" each).
nlohmann::json to_json(const MetricsSummary& summary);

}  // namespace stegnav::dataset
