// ObjectNav (HM3D) episode files, read strictly and written as habitat-lab's.
#include <nlohmann/json.hpp>

#include "stegnav/core/json_node.hpp"
#include "stegnav/dataset/objectnav_episode.hpp"
#include "stegnav/dataset/text_file.hpp"

namespace stegnav::dataset {
namespace {

ObjectNavGoal read_goal(const JsonNode& node, const std::string& key) {
  ObjectNavGoal goal;
  const JsonNode id = node.at("object_id");
  const int object_id = id.integer();
  if (object_id < 0) id.fail("must be >= 0");
  goal.object_id = static_cast<std::uint32_t>(object_id);
  if (auto name = node.find("object_name")) goal.object_name = name->string();
  if (auto category = node.find("object_category")) goal.object_category = category->string();
  if (goal.object_category.empty()) {
    // the key is "<scene file>_<category>" and scene files end in ".glb"
    const size_t glb = key.find(".glb_");
    goal.object_category = glb == std::string::npos ? key : key.substr(glb + 5);
  }
  goal.position_m = node.at("position").vec3();
  const JsonNode views = node.at("view_points");
  for (size_t i = 0; i < views.array_size(); ++i) {
    const JsonNode view = views.element(i);
    const JsonNode state = view.at("agent_state");
    goal.view_points.push_back({{state.at("position").vec3(), state.at("rotation").quat()}, view.at("iou").number()});
  }
  return goal;
}

ObjectNavEpisode read_objectnav_episode(const JsonNode& raw) {
  ObjectNavEpisode episode;
  const JsonNode id = raw.at("episode_id");
  if (id.json().is_number_integer()) {
    episode.episode_id = EpisodeId(std::to_string(id.json().get<long long>()));
  } else {
    episode.episode_id = EpisodeId(id.string());
  }
  const JsonNode node = raw.within(cat("episode ", episode.episode_id.str(), ": "), "");
  episode.scene_id = node.at("scene_id").string();
  if (auto config = node.find("scene_dataset_config")) episode.scene_dataset_config = config->string();
  episode.start.position_m = node.at("start_position").vec3();
  episode.start.rotation_xyzw = node.at("start_rotation").quat();
  episode.object_category = node.at("object_category").string();
  const JsonNode info = node.at("info");
  episode.geodesic_distance_m = info.at("geodesic_distance").number();
  if (auto euclid = info.find("euclidean_distance")) episode.euclidean_distance_m = euclid->number();
  if (auto closest = info.find("closest_goal_object_id")) episode.closest_goal_object_id = closest->integer();
  return episode;
}

nlohmann::json goal_json(const ObjectNavGoal& goal) {
  nlohmann::json views = nlohmann::json::array();
  for (const ViewPoint& view : goal.view_points) {
    views.push_back({{"agent_state",
                      {{"position", vec3_json(view.agent_state.position_m)},
                       {"rotation", quat_json(view.agent_state.rotation_xyzw)}}},
                     {"iou", round5(view.iou)}});
  }
  return {{"position", vec3_json(goal.position_m)},
          {"radius", nullptr},
          {"object_id", goal.object_id},
          {"object_name", goal.object_name.empty() ? nlohmann::json(nullptr) : nlohmann::json(goal.object_name)},
          {"object_category", goal.object_category},
          {"room_id", nullptr},
          {"room_name", nullptr},
          {"view_points", views}};
}

nlohmann::json episode_json(const ObjectNavEpisode& episode) {
  nlohmann::json info = {{"geodesic_distance", round5(episode.geodesic_distance_m)}};
  if (episode.euclidean_distance_m >= 0.0) info["euclidean_distance"] = round5(episode.euclidean_distance_m);
  if (episode.closest_goal_object_id >= 0) info["closest_goal_object_id"] = episode.closest_goal_object_id;
  return {{"episode_id", episode.episode_id.str()},
          {"scene_id", episode.scene_id},
          {"scene_dataset_config", episode.scene_dataset_config},
          {"additional_obj_config_paths", nlohmann::json::array()},
          {"start_position", vec3_json(episode.start.position_m)},
          {"start_rotation", quat_json(episode.start.rotation_xyzw)},
          {"info", info},
          {"goals", nlohmann::json::array()},
          {"start_room", nullptr},
          {"shortest_paths", nullptr},
          {"object_category", episode.object_category}};
}

}  // namespace

const std::vector<ObjectNavGoal>& episode_goals(const ObjectNavFile& file, const ObjectNavEpisode& episode) {
  const std::string key = goal_key(episode.scene_id, episode.object_category);
  const auto it = file.goals_by_category.find(key);
  if (it == file.goals_by_category.end() || it->second.empty()) {
    throw Error(cat(file.source.empty() ? "" : file.source + ": ", "episode ", episode.episode_id.str(),
                    ": object_category = \"", episode.object_category, "\": no goals_by_category[\"", key,
                    "\"] in the file"));
  }
  return it->second;
}

ObjectNavFile objectnav_from_json(const nlohmann::json& json, const std::string& source) {
  const JsonNode root(json, source, "", "");
  ObjectNavFile file;
  file.source = source;
  for (const auto& [key, list] : root.at("goals_by_category").members()) {
    std::vector<ObjectNavGoal>& goals = file.goals_by_category[key];
    for (size_t i = 0; i < list.array_size(); ++i) goals.push_back(read_goal(list.element(i), key));
  }
  const JsonNode episodes = root.at("episodes");
  for (size_t i = 0; i < episodes.array_size(); ++i) file.episodes.push_back(read_objectnav_episode(episodes.element(i)));
  for (const ObjectNavEpisode& episode : file.episodes) episode_goals(file, episode);
  return file;
}

nlohmann::json objectnav_to_json(const ObjectNavFile& file) {
  nlohmann::json episodes = nlohmann::json::array();
  for (const ObjectNavEpisode& episode : file.episodes) episodes.push_back(episode_json(episode));
  nlohmann::json goals = nlohmann::json::object();
  for (const auto& [key, list] : file.goals_by_category) {
    nlohmann::json entries = nlohmann::json::array();
    for (const ObjectNavGoal& goal : list) entries.push_back(goal_json(goal));
    goals[key] = entries;
  }
  nlohmann::json task_ids = nlohmann::json::object();
  for (size_t i = 0; i < kObjectNavCategories.size(); ++i) task_ids[kObjectNavCategories[i]] = i;
  return {{"episodes", episodes},
          {"goals_by_category", goals},
          {"category_to_task_category_id", task_ids},
          {"category_to_scene_annotation_category_id", task_ids}};
}

ObjectNavFile read_objectnav_file(const std::string& path) {
  return objectnav_from_json(read_json_text_file(path), path);
}

void write_objectnav_file(const std::string& path, const ObjectNavFile& file) {
  write_text_file(path, objectnav_to_json(file).dump());
}

}  // namespace stegnav::dataset
