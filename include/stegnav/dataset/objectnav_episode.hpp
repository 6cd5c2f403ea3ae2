#pragma once
// ObjectNav (HM3D, habitat-lab's ObjectNav v1/v2 episodes): one target
// category an episode; any instance of it ends the episode at one of its
// view points. A file holds one scene's episodes and its goals_by_category,
// keyed "<scene file>_<category>" as GOAT-Bench's goals.
//
//   episodes: [{ episode_id, scene_id, scene_dataset_config, start_position,
//                start_rotation, object_category,
//                info: { geodesic_distance, euclidean_distance, closest_goal_object_id } }]
//   goals_by_category: { "X.basis.glb_chair": [{ object_id (semantic id), object_name,
//                object_category, position, view_points: [{ agent_state, iou }] }] }
#include <array>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/dataset/goat_episode.hpp"

namespace stegnav::dataset {

// HM3D ObjectNav's six categories, in habitat-lab's task id order.
constexpr std::array<const char*, 6> kObjectNavCategories = {"chair", "bed", "plant", "toilet", "tv_monitor", "sofa"};

struct ObjectNavGoal {
  std::uint32_t object_id = 0;  // semantic instance id
  std::string object_name;      // "chair_12"; "" when the file has none
  std::string object_category;
  Vec3f position_m = Vec3f::Zero();
  std::vector<ViewPoint> view_points;
};

struct ObjectNavEpisode {
  EpisodeId episode_id;
  std::string scene_id;
  std::string scene_dataset_config;
  AgentPose start;
  std::string object_category;
  double geodesic_distance_m = 0.0;    // info.geodesic_distance: start to the nearest view point
  double euclidean_distance_m = -1.0;  // info.euclidean_distance; -1 when absent
  std::int64_t closest_goal_object_id = -1;  // info.closest_goal_object_id; -1 when absent
};

struct ObjectNavFile {
  std::string source;
  std::vector<ObjectNavEpisode> episodes;
  std::map<std::string, std::vector<ObjectNavGoal>> goals_by_category;
};

// The goals of an episode's category; throws naming the file, the episode
// and object_category when the file has none.
const std::vector<ObjectNavGoal>& episode_goals(const ObjectNavFile& file, const ObjectNavEpisode& episode);

// Strict on the fields used, tolerant of others (as goat_io.hpp).
ObjectNavFile objectnav_from_json(const nlohmann::json& json, const std::string& source);
nlohmann::json objectnav_to_json(const ObjectNavFile& file);
ObjectNavFile read_objectnav_file(const std::string& path);
void write_objectnav_file(const std::string& path, const ObjectNavFile& file);

}  // namespace stegnav::dataset
