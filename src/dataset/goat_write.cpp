// Writing GOAT-Bench episode files in the real files' layout.
#include <nlohmann/json.hpp>

#include "stegnav/core/json_node.hpp"
#include "stegnav/dataset/goat_io.hpp"
#include "stegnav/dataset/text_file.hpp"

namespace stegnav::dataset {
namespace {

nlohmann::json episode_id_json(const EpisodeId& id) {
  const std::string& text = id.str();
  const bool digits = !text.empty() && text.size() < 10 && text.find_first_not_of("0123456789") == std::string::npos;
  if (digits) return std::stoi(text);
  return text;
}

nlohmann::json task_json(const Subtask& task) {
  nlohmann::json tuple = {task.object_category, std::string(to_string(task.modality)),
                          task.object_id.empty() ? nlohmann::json(nullptr) : nlohmann::json(task.object_id.str())};
  if (task.modality == Modality::image) tuple.push_back(task.image_index);
  return tuple;
}

nlohmann::json image_goal_json(const ImageGoal& image) {
  // the camera at full precision, so the image can be rendered again
  nlohmann::json json = {{"position", {image.position_m.x(), image.position_m.y(), image.position_m.z()}},
                         {"rotation", image.rotation_xyzw},
                         {"hfov", image.hfov_deg},
                         {"image_dimensions", {image.height_px, image.width_px}},  // [height, width], as habitat-sim reads it
                         {"frame_coverage", image.frame_coverage},
                         {"object_coverage", image.object_coverage}};
  if (!image.image_path.empty()) json["image_path"] = image.image_path;
  return json;
}

nlohmann::json instance_json(const GoalInstance& instance) {
  nlohmann::json views = nlohmann::json::array();
  for (const ViewPoint& view : instance.view_points) {
    views.push_back({{"agent_state",
                      {{"position", vec3_json(view.agent_state.position_m)},
                       {"rotation", quat_json(view.agent_state.rotation_xyzw)}}},
                     {"iou", round5(view.iou)}});
  }
  nlohmann::json json = {{"object_category", instance.object_category},
                         {"object_id", instance.object_id.str()},
                         {"position", vec3_json(instance.position_m)},
                         {"view_points", views},
                         {"children_object_categories", instance.children_object_categories}};
  if (!instance.image_goals.empty()) {
    nlohmann::json images = nlohmann::json::array();
    for (const ImageGoal& image : instance.image_goals) images.push_back(image_goal_json(image));
    json["image_goals"] = images;
  }
  if (!instance.lang_desc.empty()) json["lang_desc"] = instance.lang_desc;
  return json;
}

}  // namespace

nlohmann::json goat_to_json(const GoatFile& file) {
  nlohmann::json episodes = nlohmann::json::array();
  for (const GoatEpisode& episode : file.episodes) {
    nlohmann::json tasks = nlohmann::json::array();
    for (const Subtask& task : episode.tasks) tasks.push_back(task_json(task));
    episodes.push_back({{"episode_id", episode_id_json(episode.episode_id)},
                        {"start_position", vec3_json(episode.start.position_m)},
                        {"start_rotation", quat_json(episode.start.rotation_xyzw)},
                        {"scene_id", episode.scene_id},
                        {"scene_dataset_config", episode.scene_dataset_config},
                        {"tasks", tasks}});
  }
  nlohmann::json goals = nlohmann::json::object();
  for (const auto& [key, instances] : file.goals) {
    nlohmann::json list = nlohmann::json::array();
    for (const GoalInstance& instance : instances) list.push_back(instance_json(instance));
    goals[key] = list;
  }
  return {{"episodes", episodes}, {"goals", goals}};
}

void write_goat_file(const std::string& path, const GoatFile& file) {
  write_text_file(path, goat_to_json(file).dump());
}

}  // namespace stegnav::dataset
