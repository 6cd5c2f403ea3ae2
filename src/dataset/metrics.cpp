#include "stegnav/dataset/metrics.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"

namespace stegnav::dataset {
namespace {

const SuccessProtocol kProtocols[] = {
    {"paper", 1.0, 500},
    {"goat-official", 0.25, 500},
    {"objectnav", 0.1, 500},
};

struct Sums {
  size_t count = 0;
  double success = 0.0, spl = 0.0;
  void add(double s, double p) {
    ++count;
    success += s;
    spl += p;
  }
  MeanScores mean() const {
    if (count == 0) return {};
    return {count, success / count, spl / count};
  }
};

nlohmann::json mean_json(const MeanScores& mean, const char* definition) {
  return {{"count", mean.count}, {"success_rate", mean.success_rate}, {"spl", mean.spl}, {"definition", definition}};
}

}  // namespace

SuccessProtocol success_protocol(const std::string& name) {
  for (const SuccessProtocol& protocol : kProtocols) {
    if (protocol.name == name) return protocol;
  }
  throw Error(cat("success protocol \"", name, "\": unknown (expected paper, goat-official or objectnav)"));
}

std::vector<std::string> success_protocol_names() {
  std::vector<std::string> names;
  for (const SuccessProtocol& protocol : kProtocols) names.push_back(protocol.name);
  return names;
}

nlohmann::json to_json(const SuccessProtocol& protocol) {
  return {{"name", protocol.name},
          {"success_distance_m", protocol.success_distance_m},
          {"max_steps_per_subtask", protocol.max_steps},
          {"distance_to", "view_points (geodesic)"}};
}

double spl(bool success, double d0_m, double path_length_m) {
  STEGNAV_CHECK(d0_m > 0.0, "SPL needs a positive start distance");
  if (!success) return 0.0;
  return d0_m / std::max(d0_m, path_length_m);
}

SubtaskScore score_subtask(const SubtaskRecord& record, const SuccessProtocol& protocol) {
  SubtaskScore score;
  score.success = record.called_stop && record.steps <= protocol.max_steps &&
                  std::isfinite(record.stop_distance_m) && record.stop_distance_m <= protocol.success_distance_m;
  score.spl = spl(score.success, record.d0_m, record.path_length_m);
  return score;
}

MetricsSummary summarise(const std::vector<SubtaskRecord>& records, const SuccessProtocol& protocol) {
  MetricsSummary summary;
  summary.protocol = protocol;
  Sums all;
  std::map<Modality, Sums> modality;
  std::map<std::pair<std::string, EpisodeId>, Sums> episode;
  for (const SubtaskRecord& record : records) {
    const SubtaskScore score = score_subtask(record, protocol);
    all.add(score.success, score.spl);
    modality[record.modality].add(score.success, score.spl);
    episode[{record.scene_id, record.episode_id}].add(score.success, score.spl);
  }
  summary.subtask_mean = all.mean();
  for (const auto& [m, sums] : modality) summary.per_modality[m] = sums.mean();
  // GOAT-Bench style: each episode's mean first, then the mean of those
  Sums episodes;
  for (const auto& [id, sums] : episode) {
    const MeanScores mean = sums.mean();
    episodes.add(mean.success_rate, mean.spl);
  }
  summary.episode_mean = episodes.mean();
  summary.episodes = episode.size();
  return summary;
}

nlohmann::json to_json(const MetricsSummary& summary) {
  nlohmann::json per_modality = nlohmann::json::object();
  for (const auto& [m, mean] : summary.per_modality) {
    per_modality[std::string(to_string(m))] = mean_json(mean, "mean over the subtasks of this modality");
  }
  return {{"protocol", to_json(summary.protocol)},
          {"episodes", summary.episodes},
          {"subtask_mean", mean_json(summary.subtask_mean, "mean over all subtasks")},
          {"per_modality", per_modality},
          {"episode_mean", mean_json(summary.episode_mean,
                                     "GOAT-Bench style: mean over episodes of each episode's mean over its subtasks")}};
}

}  // namespace stegnav::dataset
