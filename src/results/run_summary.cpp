#include "stegnav/results/run_summary.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"

namespace stegnav::results {
namespace {

nlohmann::json mean_json(const dataset::MeanScores& mean) {
  return {{"count", mean.count}, {"success_rate", mean.success_rate}, {"spl", mean.spl}};
}

bool before(const SubtaskResult& a, const SubtaskResult& b) {
  const dataset::SubtaskRecord& x = a.record;
  const dataset::SubtaskRecord& y = b.record;
  return std::tie(x.scene_id, x.episode_id, x.subtask_index) < std::tie(y.scene_id, y.episode_id, y.subtask_index);
}

}  // namespace

RunSummary summarise_run(std::vector<SubtaskResult> subtasks, const std::vector<EpisodeResult>& episodes,
                         const dataset::SuccessProtocol& protocol, const std::string& profile, double wall_seconds) {
  std::sort(subtasks.begin(), subtasks.end(), before);
  RunSummary summary;
  summary.profile = profile;
  summary.wall_seconds = wall_seconds;
  for (ErrorCategory category : kErrorCategories) summary.failures_by_category[category] = 0;
  summary.failures_by_category[ErrorCategory::none] = 0;

  std::vector<dataset::SubtaskRecord> records;
  records.reserve(subtasks.size());
  for (const SubtaskResult& s : subtasks) {
    const dataset::SubtaskScore score = dataset::score_subtask(s.record, protocol);
    if (score.success != s.success) {
      throw Error(cat("subtask ", s.record.subtask_index, " of episode ", s.record.episode_id.str(), " of scene ",
                      s.record.scene_id, ": success = ", s.success ? "true" : "false", " but its record scores ",
                      score.success ? "true" : "false", " under protocol ", protocol.name,
                      " (results of another protocol?)"));
    }
    records.push_back(s.record);
    summary.successes += s.success;
    summary.actions += s.record.steps;
    summary.high_level_steps += s.high_level_steps;
    summary.vlm.calls += s.vlm_calls;
    summary.vlm.prompt_tokens += s.prompt_tokens;
    summary.vlm.completion_tokens += s.completion_tokens;
    summary.vlm.retries += s.vlm_retries;
    summary.vlm.fallbacks += s.vlm_fallbacks;
    summary.subtask_seconds += s.wall_seconds;
    summary.crashed_subtasks += s.crashed;
    dataset::MeanScores& by_target = s.repeated_target ? summary.repeated_targets : summary.first_targets;
    ++by_target.count;
    by_target.success_rate += s.success ? 1.0 : 0.0;
    by_target.spl += s.spl;
    if (!s.success) {
      ++summary.failures;
      ++summary.failures_by_category[s.error_category];
    }
  }
  for (const EpisodeResult& e : episodes) summary.crashed_episodes += e.crashed;
  for (dataset::MeanScores* m : {&summary.first_targets, &summary.repeated_targets}) {
    if (m->count > 0) m->success_rate /= m->count, m->spl /= m->count;
  }
  summary.metrics = dataset::summarise(records, protocol);
  summary.timed_subtasks = summary.metrics.subtask_mean.count;
  return summary;
}

nlohmann::json to_json(const RunSummary& s) {
  nlohmann::json per_modality = nlohmann::json::object();
  for (dataset::Modality m : dataset::kModalities) {
    const auto found = s.metrics.per_modality.find(m);
    per_modality[std::string(dataset::to_string(m))] =
        mean_json(found == s.metrics.per_modality.end() ? dataset::MeanScores{} : found->second);
  }
  nlohmann::json categories = nlohmann::json::object();
  for (ErrorCategory category : kErrorCategories) {
    categories[std::string(to_string(category))] = s.failures_by_category.at(category);
  }
  categories["unclassified"] = s.failures_by_category.at(ErrorCategory::none);
  const double per_hour = s.wall_seconds > 0.0 ? s.timed_subtasks * 3600.0 / s.wall_seconds : 0.0;
  return {{"profile", s.profile},
          {"protocol", to_json(s.metrics.protocol)},
          {"episodes", s.metrics.episodes},
          {"subtasks", s.metrics.subtask_mean.count},
          {"successes", s.successes},
          {"success_rate", s.metrics.subtask_mean.success_rate},
          {"spl", s.metrics.subtask_mean.spl},
          {"per_modality", per_modality},
          {"per_target", {{"first", mean_json(s.first_targets)}, {"repeated", mean_json(s.repeated_targets)}}},
          {"episode_mean", mean_json(s.metrics.episode_mean)},
          {"actions", s.actions},
          {"high_level_steps", s.high_level_steps},
          {"vlm",
           {{"calls", s.vlm.calls},
            {"prompt_tokens", s.vlm.prompt_tokens},
            {"completion_tokens", s.vlm.completion_tokens},
            {"tokens", s.vlm.prompt_tokens + s.vlm.completion_tokens},
            {"retries", s.vlm.retries},
            {"fallbacks", s.vlm.fallbacks}}},
          {"failures", s.failures},
          {"error_categories", categories},
          {"crashed_subtasks", s.crashed_subtasks},
          {"crashed_episodes", s.crashed_episodes},
          {"wall_seconds", s.wall_seconds},
          {"timing",
           {{"subtask_seconds", s.subtask_seconds},
            {"timed_subtasks", s.timed_subtasks},
            {"subtasks_per_hour", per_hour}}}};
}

nlohmann::json comparable_summary(nlohmann::json summary) {
  summary.erase("wall_seconds");
  summary.erase("timing");
  return summary;
}

void write_run_summary(const std::string& run_dir, const RunSummary& summary) {
  write_json_file(run_dir + "/" + kSummaryFile, to_json(summary));
}

}  // namespace stegnav::results
