#include "stegnav/results/episode_result.hpp"

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"

namespace stegnav::results {

nlohmann::json to_json(const EpisodeResult& result) {
  return {{"scene", result.key.scene},       {"episode", result.key.episode},
          {"subtasks", result.subtasks},     {"successes", result.successes},
          {"mean_spl", result.mean_spl},     {"wall_seconds", result.wall_seconds},
          {"crashed", result.crashed},       {"error", result.error}};
}

EpisodeResult episode_result_from_json(const nlohmann::json& j) {
  JsonFields fields(j, "episode");
  EpisodeResult result;
  result.key.scene = fields.required<std::string>("scene");
  result.key.episode = fields.required<std::string>("episode");
  result.subtasks = fields.required<int>("subtasks");
  result.successes = fields.required<int>("successes");
  if (result.subtasks < 0 || result.successes < 0 || result.successes > result.subtasks) {
    throw Error(cat(fields.where("successes"), " = ", result.successes, ": must be in [0, subtasks = ",
                    result.subtasks, "]"));
  }
  result.mean_spl = fields.required<double>("mean_spl");
  result.wall_seconds = fields.required<double>("wall_seconds");
  result.crashed = fields.required<bool>("crashed");
  result.error = fields.required<std::string>("error");
  fields.finish();
  return result;
}

}  // namespace stegnav::results
