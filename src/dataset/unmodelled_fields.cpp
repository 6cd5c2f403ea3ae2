// The fields of a GOAT-Bench file the reader ignores.
#include "stegnav/dataset/unmodelled_fields.hpp"

#include <set>

#include <nlohmann/json.hpp>

namespace stegnav::dataset {
namespace {

// Counts the keys of `object` not in `known` under `path`.
void count_unknown(const nlohmann::json& object, const std::set<std::string>& known, const std::string& path,
                   std::map<std::string, size_t>* out) {
  if (!object.is_object()) return;
  for (const auto& [key, value] : object.items()) {
    if (!known.count(key)) ++(*out)[path + "." + key];
  }
}

template <typename Visit>
void each(const nlohmann::json& node, const char* key, Visit&& visit) {
  if (!node.is_object() || !node.contains(key) || !node.at(key).is_array()) return;
  for (const nlohmann::json& element : node.at(key)) visit(element);
}

}  // namespace

std::map<std::string, size_t> unmodelled_fields(const nlohmann::json& file) {
  std::map<std::string, size_t> out;
  if (!file.is_object()) return out;
  for (const auto& [key, value] : file.items()) {
    if (key != "episodes" && key != "goals") ++out[key];
  }
  each(file, "episodes", [&](const nlohmann::json& episode) {
    count_unknown(episode, {"episode_id", "start_position", "start_rotation", "scene_id", "scene_dataset_config", "tasks"},
                  "episodes[]", &out);
  });
  if (!file.contains("goals") || !file.at("goals").is_object()) return out;
  for (const auto& [key, instances] : file.at("goals").items()) {
    if (!instances.is_array()) continue;
    for (const nlohmann::json& instance : instances) {
      count_unknown(instance,
                    {"object_category", "object_id", "position", "view_points", "lang_desc", "image_goals",
                     "children_object_categories"},
                    "goals.*[]", &out);
      each(instance, "view_points", [&](const nlohmann::json& view) {
        count_unknown(view, {"agent_state", "iou"}, "goals.*[].view_points[]", &out);
        if (view.is_object() && view.contains("agent_state")) {
          count_unknown(view.at("agent_state"), {"position", "rotation"}, "goals.*[].view_points[].agent_state", &out);
        }
      });
      each(instance, "image_goals", [&](const nlohmann::json& image) {
        count_unknown(image,
                      {"position", "rotation", "hfov", "image_dimensions", "frame_coverage", "object_coverage", "image_path"},
                      "goals.*[].image_goals[]", &out);
      });
    }
  }
  return out;
}

}  // namespace stegnav::dataset
