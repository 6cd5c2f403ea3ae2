#include "stegnav/dataset/goat_episode.hpp"

#include "stegnav/core/error.hpp"

namespace stegnav::dataset {
namespace {

// The instances under goals[key]; throws naming the subtask field otherwise.
const std::vector<GoalInstance>& goals_at(const GoatFile& file, const GoatEpisode& episode, size_t task,
                                          const std::string& category, const char* field) {
  const std::string key = goal_key(episode.scene_id, category);
  const auto it = file.goals.find(key);
  if (it == file.goals.end()) {
    throw Error(cat(episode_context(file, episode), "tasks[", task, "]", field, " = \"", category,
                    "\": no goals[\"", key, "\"] in the file"));
  }
  return it->second;
}

const GoalInstance& named_instance(const GoatFile& file, const GoatEpisode& episode, size_t task) {
  const Subtask& subtask = episode.tasks[task];
  const std::vector<GoalInstance>& instances = goals_at(file, episode, task, subtask.object_category, "[0]");
  for (const GoalInstance& instance : instances) {
    if (instance.object_id == subtask.object_id) return instance;
  }
  throw Error(cat(episode_context(file, episode), "tasks[", task, "][2] = \"", subtask.object_id.str(),
                  "\": no such object_id in goals[\"", goal_key(episode.scene_id, subtask.object_category),
                  "\"] (", instances.size(), " instances)"));
}

}  // namespace

std::string_view to_string(Modality modality) {
  switch (modality) {
    case Modality::object: return "object";
    case Modality::description: return "description";
    case Modality::image: return "image";
  }
  return "?";
}

std::optional<Modality> parse_modality(std::string_view name) {
  for (Modality modality : kModalities) {
    if (to_string(modality) == name) return modality;
  }
  return std::nullopt;
}

std::string scene_file_of(const std::string& scene_id) {
  const size_t slash = scene_id.find_last_of('/');
  return slash == std::string::npos ? scene_id : scene_id.substr(slash + 1);
}

std::string goal_key(const std::string& scene_id, const std::string& category) {
  return scene_file_of(scene_id) + "_" + category;
}

std::string episode_context(const GoatFile& file, const GoatEpisode& episode) {
  return cat(file.source.empty() ? "" : file.source + ": ", "episode ", episode.episode_id.str(), ": ");
}

std::vector<const GoalInstance*> accepted_instances(const GoatFile& file, const GoatEpisode& episode,
                                                    size_t task) {
  STEGNAV_CHECK(task < episode.tasks.size(), "subtask index out of range");
  const Subtask& subtask = episode.tasks[task];
  std::vector<const GoalInstance*> accepted;
  if (subtask.modality != Modality::object) {
    const GoalInstance& instance = named_instance(file, episode, task);
    if (subtask.modality == Modality::image &&
        (subtask.image_index < 0 || subtask.image_index >= static_cast<int>(instance.image_goals.size()))) {
      throw Error(cat(episode_context(file, episode), "tasks[", task, "][3] = ", subtask.image_index,
                      ": out of range, \"", instance.object_id.str(), "\" has ", instance.image_goals.size(),
                      " image_goals"));
    }
    if (subtask.modality == Modality::description && instance.lang_desc.empty()) {
      throw Error(cat(episode_context(file, episode), "tasks[", task, "][2] = \"", instance.object_id.str(),
                      "\": a description task's instance needs a lang_desc"));
    }
    accepted.push_back(&instance);
    return accepted;
  }
  // object: the category's instances, then those of its children categories
  // (as GOAT-Bench's loader, the children listed by the category's first instance)
  const std::vector<GoalInstance>& own = goals_at(file, episode, task, subtask.object_category, "[0]");
  for (const GoalInstance& instance : own) accepted.push_back(&instance);
  if (own.empty()) return accepted;
  for (const std::string& child : own.front().children_object_categories) {
    for (const GoalInstance& instance : goals_at(file, episode, task, child, "[0] (a child category)")) {
      accepted.push_back(&instance);
    }
  }
  return accepted;
}

std::vector<Vec3f> view_point_positions(const std::vector<const GoalInstance*>& instances) {
  std::vector<Vec3f> points;
  for (const GoalInstance* instance : instances) {
    for (const ViewPoint& view : instance->view_points) points.push_back(view.agent_state.position_m);
  }
  return points;
}

void validate_goat_file(const GoatFile& file) {
  for (const GoatEpisode& episode : file.episodes) {
    for (size_t task = 0; task < episode.tasks.size(); ++task) accepted_instances(file, episode, task);
  }
}

}  // namespace stegnav::dataset
