#include "stegnav/results/subtask_result.hpp"

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"

namespace stegnav::results {
namespace {

struct CategoryName {
  ErrorCategory category;
  const char* key;
  const char* label;  // as the paper's error-analysis section names it
};
constexpr CategoryName kNames[] = {
    {ErrorCategory::none, "none", "No failure"},
    {ErrorCategory::inefficient_exploration, "inefficient_exploration", "Inefficient exploration"},
    {ErrorCategory::memory_recall_failure, "memory_recall_failure", "Memory recall failure"},
    {ErrorCategory::target_grounding_failure, "target_grounding_failure", "Target grounding failure"},
    {ErrorCategory::execution_or_stopping_failure, "execution_or_stopping_failure", "Execution or stopping failure"},
    {ErrorCategory::same_category_instance_confusion, "same_category_instance_confusion",
     "Same-category instance confusion"},
};

const CategoryName& name_of(ErrorCategory category) {
  for (const CategoryName& name : kNames) {
    if (name.category == category) return name;
  }
  STEGNAV_CHECK(false, "unknown error category");
  return kNames[0];
}

}  // namespace

std::string_view to_string(ErrorCategory category) { return name_of(category).key; }

std::optional<ErrorCategory> parse_error_category(std::string_view name) {
  for (const CategoryName& entry : kNames) {
    if (name == entry.key) return entry.category;
  }
  return std::nullopt;
}

std::string_view display_name(ErrorCategory category) { return name_of(category).label; }

nlohmann::json to_json(const SubtaskResult& result) {
  const dataset::SubtaskRecord& r = result.record;
  nlohmann::json stop = nullptr;  // JSON has no infinity: an unreachable stop is null
  if (std::isfinite(r.stop_distance_m)) stop = r.stop_distance_m;
  return {{"scene", r.scene_id},
          {"episode", r.episode_id.str()},
          {"index", r.subtask_index},
          {"modality", std::string(dataset::to_string(r.modality))},
          {"category", result.category},
          {"success", result.success},
          {"spl", result.spl},
          {"d0", r.d0_m},
          {"path_length", r.path_length_m},
          {"stop_distance", stop},
          {"actions", r.steps},
          {"steps", result.high_level_steps},
          {"called_stop", r.called_stop},
          {"vlm_calls", result.vlm_calls},
          {"prompt_tokens", result.prompt_tokens},
          {"completion_tokens", result.completion_tokens},
          {"tokens", result.tokens()},
          {"vlm_retries", result.vlm_retries},
          {"vlm_fallbacks", result.vlm_fallbacks},
          {"wall_seconds", result.wall_seconds},
          {"error_category", std::string(to_string(result.error_category))},
          {"failure_reason", result.failure_reason},
          {"crashed", result.crashed},
          {"repeated_target", result.repeated_target}};
}

SubtaskResult subtask_result_from_json(const nlohmann::json& j) {
  JsonFields fields(j, "subtask");
  SubtaskResult result;
  dataset::SubtaskRecord& r = result.record;
  r.scene_id = fields.required<std::string>("scene");
  r.episode_id = dataset::EpisodeId(fields.required<std::string>("episode"));
  r.subtask_index = fields.required<int>("index");
  if (r.subtask_index < 0) throw Error(cat(fields.where("index"), " = ", r.subtask_index, ": must be >= 0"));
  const std::string modality = fields.required<std::string>("modality");
  const std::optional<dataset::Modality> parsed_modality = dataset::parse_modality(modality);
  if (!parsed_modality) {
    throw Error(cat(fields.where("modality"), " = \"", modality, "\": must be object, description or image"));
  }
  r.modality = *parsed_modality;
  result.category = fields.required<std::string>("category");
  result.success = fields.required<bool>("success");
  result.spl = fields.required<double>("spl");
  if (!(result.spl >= 0.0 && result.spl <= 1.0)) {
    throw Error(cat(fields.where("spl"), " = ", result.spl, ": must be in [0, 1]"));
  }
  r.d0_m = fields.required<double>("d0");
  if (!(r.d0_m > 0.0)) throw Error(cat(fields.where("d0"), " = ", r.d0_m, ": must be > 0 (metres)"));
  r.path_length_m = fields.required<double>("path_length");
  if (!fields.has("stop_distance")) throw Error(cat(fields.where("stop_distance"), ": missing"));
  r.stop_distance_m = std::numeric_limits<double>::infinity();
  nlohmann::json stop;
  fields.read("stop_distance", &stop);
  if (!stop.is_null()) {
    if (!stop.is_number()) throw Error(cat(fields.where("stop_distance"), ": expected a number or null, got ", stop.dump()));
    r.stop_distance_m = stop.get<double>();
  }
  r.steps = fields.required<int>("actions");
  result.high_level_steps = fields.required<int>("steps");
  r.called_stop = fields.required<bool>("called_stop");
  result.vlm_calls = fields.required<int>("vlm_calls");
  result.prompt_tokens = fields.required<long long>("prompt_tokens");
  result.completion_tokens = fields.required<long long>("completion_tokens");
  const long long tokens = fields.required<long long>("tokens");
  if (tokens != result.tokens()) {
    throw Error(cat(fields.where("tokens"), " = ", tokens, ": must equal prompt_tokens + completion_tokens (",
                    result.tokens(), ")"));
  }
  result.vlm_retries = fields.required<int>("vlm_retries");
  result.vlm_fallbacks = fields.required<int>("vlm_fallbacks");
  result.wall_seconds = fields.required<double>("wall_seconds");
  const std::string category = fields.required<std::string>("error_category");
  const std::optional<ErrorCategory> parsed_category = parse_error_category(category);
  if (!parsed_category) throw Error(cat(fields.where("error_category"), " = \"", category, "\": unknown category"));
  result.error_category = *parsed_category;
  result.failure_reason = fields.required<std::string>("failure_reason");
  result.crashed = fields.required<bool>("crashed");
  fields.read("repeated_target", &result.repeated_target);  // absent in runs before 2026-12-15
  fields.finish();
  return result;
}

}  // namespace stegnav::results
