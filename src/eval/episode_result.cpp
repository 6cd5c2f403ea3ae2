#include "stegnav/eval/episode_result.hpp"

#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"

namespace stegnav::eval {
namespace {

template <typename T>
T need(JsonFields& fields, const char* key) {
  if (!fields.has(key)) throw Error(cat(fields.where(key), ": missing"));
  T value{};
  fields.read(key, &value);
  return value;
}

}  // namespace

nlohmann::json to_json(const EpisodeResult& result) {
  return {{"scene", result.key.scene},       {"episode", result.key.episode},
          {"subtasks", result.subtasks},     {"successes", result.successes},
          {"mean_spl", result.mean_spl},     {"wall_seconds", result.wall_seconds},
          {"crashed", result.crashed},       {"error", result.error}};
}

EpisodeResult episode_result_from_json(const nlohmann::json& j) {
  JsonFields fields(j, "episode");
  EpisodeResult result;
  result.key.scene = need<std::string>(fields, "scene");
  result.key.episode = need<std::string>(fields, "episode");
  result.subtasks = need<int>(fields, "subtasks");
  result.successes = need<int>(fields, "successes");
  if (result.subtasks < 0 || result.successes < 0 || result.successes > result.subtasks) {
    throw Error(cat(fields.where("successes"), " = ", result.successes, ": must be in [0, subtasks = ",
                    result.subtasks, "]"));
  }
  result.mean_spl = need<double>(fields, "mean_spl");
  result.wall_seconds = need<double>(fields, "wall_seconds");
  result.crashed = need<bool>(fields, "crashed");
  result.error = need<std::string>(fields, "error");
  fields.finish();
  return result;
}

}  // namespace stegnav::eval
