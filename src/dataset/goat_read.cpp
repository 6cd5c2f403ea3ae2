// Reading GOAT-Bench episode files: strict on what is used, tolerant of the rest.
#include "stegnav/dataset/goat_io.hpp"

#include <nlohmann/json.hpp>

#include "stegnav/core/json_node.hpp"
#include "stegnav/dataset/text_file.hpp"

namespace stegnav::dataset {
namespace {

AgentPose read_agent_state(const JsonNode& node) {
  AgentPose pose;
  pose.position_m = node.at("position").vec3();
  pose.rotation_xyzw = node.at("rotation").quat();
  return pose;
}

ImageGoal read_image_goal(const JsonNode& node) {
  ImageGoal image;
  image.position_m = node.at("position").vec3();
  image.rotation_xyzw = node.at("rotation").quat();
  image.hfov_deg = node.at("hfov").number();
  if (!(image.hfov_deg > 0.0 && image.hfov_deg < 180.0)) node.at("hfov").fail("must be in (0, 180)");
  const JsonNode dims = node.at("image_dimensions");
  dims.expect_size(2);
  // habitat-sim's resolution order: [height, width]
  image.height_px = dims.element(0).integer();
  image.width_px = dims.element(1).integer();
  if (image.width_px < 1 || image.height_px < 1) dims.fail("must be positive");
  image.frame_coverage = node.at("frame_coverage").number();
  image.object_coverage = node.at("object_coverage").number();
  if (auto path = node.find("image_path")) image.image_path = path->string();
  return image;
}

GoalInstance read_instance(const JsonNode& node) {
  GoalInstance instance;
  instance.object_category = node.at("object_category").string();
  instance.object_id = GoalObjectId(node.at("object_id").string());
  instance.position_m = node.at("position").vec3();
  if (auto children = node.find("children_object_categories")) instance.children_object_categories = children->strings();
  if (auto lang = node.find("lang_desc")) instance.lang_desc = lang->string();
  const JsonNode views = node.at("view_points");
  for (size_t i = 0; i < views.array_size(); ++i) {
    const JsonNode view = views.element(i);
    instance.view_points.push_back({read_agent_state(view.at("agent_state")), view.at("iou").number()});
  }
  if (auto images = node.find("image_goals")) {
    for (size_t i = 0; i < images->array_size(); ++i) instance.image_goals.push_back(read_image_goal(images->element(i)));
  }
  return instance;
}

GoalsByKey read_goals(const JsonNode& node) {
  GoalsByKey goals;
  for (const auto& [key, list] : node.members()) {
    std::vector<GoalInstance>& instances = goals[key];
    for (size_t i = 0; i < list.array_size(); ++i) instances.push_back(read_instance(list.element(i)));
  }
  return goals;
}

// [category, type, object_id, image_index?]
Subtask read_task(const JsonNode& node) {
  const size_t size = node.array_size();
  if (size != 3 && size != 4) node.fail(cat("expected [category, type, object_id, image_index?], got ", size, " elements"));
  Subtask task;
  task.object_category = node.element(0).string();
  const JsonNode type = node.element(1);
  const std::optional<Modality> modality = parse_modality(type.string());
  if (!modality) type.fail(cat("unknown task type \"", type.string(), "\" (expected object, description or image)"));
  task.modality = *modality;
  const JsonNode object_id = node.element(2);
  if (!object_id.is_null()) task.object_id = GoalObjectId(object_id.string());
  if (task.modality != Modality::object && task.object_id.empty()) object_id.fail_type("an object_id string");
  const bool has_index = size == 4 && !node.element(3).is_null();
  if (task.modality == Modality::image) {
    if (!has_index) node.fail("an image task needs a 4th element, the index into the goal's image_goals");
    task.image_index = node.element(3).integer();
  } else if (has_index) {
    node.element(3).fail(cat("only image tasks have an image index, this is a ", type.string(), " task"));
  }
  return task;
}

EpisodeId read_episode_id(const JsonNode& node) {
  if (node.json().is_number_integer()) return EpisodeId(std::to_string(node.json().get<long long>()));
  if (node.json().is_string()) return EpisodeId(node.string());
  node.fail_type("an integer or a string");
}

GoatEpisode read_goat_episode(const JsonNode& raw) {
  GoatEpisode episode;
  episode.episode_id = read_episode_id(raw.at("episode_id"));
  const JsonNode node = raw.within(cat("episode ", episode.episode_id.str(), ": "), "");
  episode.scene_id = node.at("scene_id").string();
  if (auto config = node.find("scene_dataset_config")) episode.scene_dataset_config = config->string();
  episode.start.position_m = node.at("start_position").vec3();
  episode.start.rotation_xyzw = node.at("start_rotation").quat();
  const JsonNode tasks = node.at("tasks");
  for (size_t i = 0; i < tasks.array_size(); ++i) episode.tasks.push_back(read_task(tasks.element(i)));
  if (episode.tasks.empty()) tasks.fail("an episode needs at least one task");
  return episode;
}

}  // namespace

GoatFile goat_from_json(const nlohmann::json& json, const std::string& source) {
  const JsonNode root(json, source, "", "");
  GoatFile file;
  file.source = source;
  file.goals = read_goals(root.at("goals"));
  const JsonNode episodes = root.at("episodes");
  for (size_t i = 0; i < episodes.array_size(); ++i) file.episodes.push_back(read_goat_episode(episodes.element(i)));
  validate_goat_file(file);
  return file;
}

GoatFile read_goat_file(const std::string& path) { return goat_from_json(read_json_text_file(path), path); }

}  // namespace stegnav::dataset
