#pragma once
// summary.json: a run's figures, computed from its result lines only.
// Deterministic: the subtasks are sorted by (scene, episode, index) before
// summing, so a resumed run (lines in another order) gives the same figures
// as an uninterrupted one. Only `wall_seconds` and `timing` depend on the
// clock; comparable_summary() removes them.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/dataset/metrics.hpp"
#include "stegnav/results/episode_result.hpp"
#include "stegnav/results/subtask_result.hpp"

namespace stegnav::results {

constexpr const char* kSummaryFile = "summary.json";

struct VlmTotals {
  long long calls = 0;
  long long prompt_tokens = 0;
  long long completion_tokens = 0;
  long long retries = 0;    // transport retries
  long long fallbacks = 0;  // replies that failed to parse after the re-ask
};

struct RunSummary {
  std::string profile;                  // the manifest's profile
  dataset::MetricsSummary metrics;      // dataset::summarise under the run's protocol
  size_t successes = 0;                 // successful subtasks
  long long actions = 0;                // low-level actions over all subtasks
  long long high_level_steps = 0;       // VLM decision steps over all subtasks
  VlmTotals vlm;
  std::map<ErrorCategory, size_t> failures_by_category;  // every category, none = failed but unclassified
  size_t failures = 0;                  // failed subtasks
  size_t crashed_subtasks = 0;
  size_t crashed_episodes = 0;
  dataset::MeanScores first_targets;     // subtasks whose target no earlier subtask of the episode had
  dataset::MeanScores repeated_targets;  // subtasks with SubtaskResult::repeated_target
  double subtask_seconds = 0.0;         // sum of the subtasks' own wall times (in seconds)
  double wall_seconds = 0.0;            // the run's elapsed time (in seconds), given by the caller
  // subtasks the timed process ran: all of them, but on --resume only those
  // it ran itself (wall_seconds is that process's), so subtasks_per_hour is
  // a rate the machine really reached; summarise_run sets it to the count
  size_t timed_subtasks = 0;
};

// Throws stegnav::Error when a line's stored success disagrees with its
// record scored under `protocol` (results of another protocol).
RunSummary summarise_run(std::vector<SubtaskResult> subtasks, const std::vector<EpisodeResult>& episodes,
                         const dataset::SuccessProtocol& protocol, const std::string& profile, double wall_seconds);

// Keys: profile, protocol, episodes, subtasks, successes, success_rate, spl
// (fractions in [0, 1]), per_modality {object, description, image: {count,
// success_rate, spl}}, episode_mean {count, success_rate, spl}, actions,
// per_target {first, repeated: {count, success_rate, spl}},
// high_level_steps, vlm {calls, prompt_tokens, completion_tokens, tokens,
// retries, fallbacks}, failures, error_categories {<category>: count,
// unclassified: count}, crashed_subtasks, crashed_episodes, wall_seconds,
// timing {subtask_seconds, timed_subtasks, subtasks_per_hour =
// timed_subtasks an hour of wall_seconds}.
nlohmann::json to_json(const RunSummary& summary);
// The summary without its clock-dependent keys (wall_seconds, timing).
nlohmann::json comparable_summary(nlohmann::json summary);

void write_run_summary(const std::string& run_dir, const RunSummary& summary);  // atomic

}  // namespace stegnav::results
