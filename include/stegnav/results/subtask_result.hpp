#pragma once
// One finished subtask as the result store writes it: a line of
// subtasks.jsonl. The metric inputs are dataset::SubtaskRecord; the rest is
// what a researcher needs to read a run (costs, the error analysis).
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/dataset/metrics.hpp"

namespace stegnav::results {

// The paper's five failure causes (Sec. Error Analysis); none on success.
enum class ErrorCategory {
  none,
  inefficient_exploration,
  memory_recall_failure,
  target_grounding_failure,
  execution_or_stopping_failure,
  same_category_instance_confusion,
};
constexpr ErrorCategory kErrorCategories[] = {
    ErrorCategory::inefficient_exploration,        ErrorCategory::memory_recall_failure,
    ErrorCategory::target_grounding_failure,       ErrorCategory::execution_or_stopping_failure,
    ErrorCategory::same_category_instance_confusion,
};
std::string_view to_string(ErrorCategory category);  // "none", "inefficient_exploration", ...
std::optional<ErrorCategory> parse_error_category(std::string_view name);
// The paper's table label, e.g. "Inefficient exploration".
std::string_view display_name(ErrorCategory category);

struct SubtaskResult {
  dataset::SubtaskRecord record;  // scene, episode, index, modality, d0, path, stop distance, steps
  std::string category;           // target category
  bool success = false;           // under the run's protocol
  double spl = 0.0;
  int high_level_steps = 0;       // VLM decision steps taken
  int vlm_calls = 0;
  long long prompt_tokens = 0;
  long long completion_tokens = 0;
  int vlm_retries = 0;            // transport retries (429, 5xx, network)
  int vlm_fallbacks = 0;          // replies that failed to parse after the re-ask
  double wall_seconds = 0.0;
  ErrorCategory error_category = ErrorCategory::none;
  std::string failure_reason;     // one line: why the analysis chose the category, or the exception
  bool crashed = false;           // the episode threw; failure_reason holds the error
  // an earlier subtask of the episode had a goal instance in common (the
  // same object asked again, or an object query whose category an earlier
  // instance query named): where long-term memory can help (ground truth,
  // for the analysis only)
  bool repeated_target = false;

  long long tokens() const { return prompt_tokens + completion_tokens; }
};

// The keys of subtasks.jsonl: scene, episode, index, modality, category,
// success, spl, d0, path_length, stop_distance (null when unreachable),
// actions, steps, called_stop, vlm_calls, prompt_tokens, completion_tokens,
// tokens, vlm_retries, vlm_fallbacks, wall_seconds, error_category,
// failure_reason, crashed, repeated_target (optional when read: false).
nlohmann::json to_json(const SubtaskResult& result);
// Throws stegnav::Error naming the missing or bad key.
SubtaskResult subtask_result_from_json(const nlohmann::json& j);

}  // namespace stegnav::results
