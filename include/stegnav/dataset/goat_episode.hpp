#pragma once
// GOAT-Bench episodes in memory, as its files hold them (see docs/datasets.md).
//
// A split is a folder content/<scene>.json.gz; each file has `episodes` (a
// start pose and a list of subtasks) and `goals`, keyed
// "<scene file>_<category>" (e.g. "TEEsavR23oF.basis.glb_pillow"), each a
// list of goal instances. A subtask names a category and a modality:
//  - object: every instance of the category, and of its children
//    categories, is accepted;
//  - description: only the named instance (its lang_desc describes it);
//  - image: only the named instance, shown by its image_goals[image_index].
// Positions are world metres (Habitat frame, y up); rotations [x, y, z, w].
#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stegnav/core/geometry.hpp"
#include "stegnav/dataset/ids.hpp"

namespace stegnav::dataset {

enum class Modality { object, description, image };
constexpr Modality kModalities[] = {Modality::object, Modality::description, Modality::image};
std::string_view to_string(Modality modality);
// nullopt for a name other than "object", "description" or "image".
std::optional<Modality> parse_modality(std::string_view name);


struct AgentPose {
  Vec3f position_m = Vec3f::Zero();     // feet on the floor (world metres)
  QuatXyzw rotation_xyzw = kIdentityXyzw;  // the body's heading (a yaw about +y)
};

// A place from which the instance counts as found.
struct ViewPoint {
  AgentPose agent_state;  // position on the navigable floor, facing the object
  double iou = 0.0;       // how well the object is seen from there, in [0, 1] (docs/datasets.md)
};

// A camera that shows the instance: what an image subtask gives the agent.
struct ImageGoal {
  Vec3f position_m = Vec3f::Zero();        // camera optical centre (world metres)
  QuatXyzw rotation_xyzw = kIdentityXyzw;  // camera rotation: yaw about +y, then pitch about x
  double hfov_deg = 90.0;                  // horizontal field of view (in degrees)
  int width_px = 512;                      // image_dimensions[0] (in pixels)
  int height_px = 512;                     // image_dimensions[1] (in pixels)
  double frame_coverage = 0.0;             // share of the image's pixels showing the object
  double object_coverage = 0.0;            // share of the object seen (docs/datasets.md)
  // stegnav's addition (not in GOAT-Bench's files): the rendered image, relative
  // to the folder of the episode file; "" when absent
  std::string image_path;
};

struct GoalInstance {
  std::string object_category;                           // e.g. "pillow"
  GoalObjectId object_id;                                // e.g. "pillow_608"
  Vec3f position_m = Vec3f::Zero();                      // the object's centre
  std::vector<std::string> children_object_categories;  // also accepted by object subtasks
  std::string lang_desc;                                 // "" when the file has none
  std::vector<ViewPoint> view_points;
  std::vector<ImageGoal> image_goals;                    // empty when the file has none
};

struct Subtask {
  std::string object_category;
  Modality modality = Modality::object;
  GoalObjectId object_id;  // the named instance; empty for object subtasks
  int image_index = -1;    // into the instance's image_goals; -1 unless an image subtask
};

struct GoatEpisode {
  EpisodeId episode_id;
  std::string scene_id;              // e.g. "hm3d/val//00800-TEEsavR23oF/TEEsavR23oF.basis.glb"
  std::string scene_dataset_config;  // kept as written
  AgentPose start;
  std::vector<Subtask> tasks;
};

// goals["<scene file>_<category>"]: the instances of one category in one scene
using GoalsByKey = std::map<std::string, std::vector<GoalInstance>>;

// One episode file: the episodes of one scene and their goals.
struct GoatFile {
  std::string source;  // the file it was read from (names it in errors); "" when built in memory
  std::vector<GoatEpisode> episodes;
  GoalsByKey goals;
};

// The last component of a scene id: "a/b//X.basis.glb" -> "X.basis.glb".
std::string scene_file_of(const std::string& scene_id);
// The goals key of a category in an episode's scene: "X.basis.glb_pillow".
std::string goal_key(const std::string& scene_id, const std::string& category);

// The instances that end subtask `task` of `episode` (see the top of this
// file). Throws stegnav::Error naming the file, episode and field when a
// category or object id is not in the goals, or an image index is out of range.
std::vector<const GoalInstance*> accepted_instances(const GoatFile& file, const GoatEpisode& episode,
                                                    size_t task);
// Every view point position of those instances.
std::vector<Vec3f> view_point_positions(const std::vector<const GoalInstance*>& instances);

// Checks that every subtask of every episode resolves (accepted_instances).
void validate_goat_file(const GoatFile& file);

// "<source>: episode <id>: " (or without the source when it is ""): how
// messages about an episode begin.
std::string episode_context(const GoatFile& file, const GoatEpisode& episode);

}  // namespace stegnav::dataset
