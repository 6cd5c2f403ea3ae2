#pragma once
// How hard a GOAT-Bench-format split is where the method matters, measured
// the same way on any split (the real val_unseen files or a generated one):
// `stegnav dataset compare REAL SYNTH`. From the episode files alone:
// subtasks and their modality mix, goal instances a scene, same-category
// distractors, description length and what descriptions say (colour, room,
// spatial relations: word lists of English, docs/datasets.md), the start's
// Euclidean distance to the first goal, storeys spanned (heights of starts and
// view points 1 m apart or more), image-goal coverage, view points per
// instance. With the split's scenes also: annotated objects and rooms
// (regions) a scene, navigable area and the start's geodesic to the first goal
// (GOAT-Bench's navmesh).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/dataset/goat_episode.hpp"

namespace stegnav::dataset {

// A sample's size and quartiles (inclusive method; 0 when empty).
struct Quartiles {
  size_t n = 0;
  double min = 0.0, q1 = 0.0, median = 0.0, q3 = 0.0, max = 0.0;
};
Quartiles quartiles_of(std::vector<double> values);

struct SplitProfile {
  std::string path;
  size_t scenes = 0, episodes = 0, subtasks = 0;
  Quartiles subtasks_per_episode;
  std::map<Modality, double> modality_share;  // of subtasks
  size_t categories = 0;                      // distinct target categories
  Quartiles goal_instances_per_scene;         // distinct goal instances in a scene's goals
  // description and image subtasks whose category has >= 2 instances in the scene's goals
  double distractor_share = 0.0;
  size_t instance_subtasks = 0;
  Quartiles description_words;  // distinct descriptions
  // shares of distinct descriptions saying each (docs/datasets.md has the word lists)
  double colour_share = 0.0, room_share = 0.0, left_right_share = 0.0, above_below_share = 0.0,
         near_share = 0.0, on_share = 0.0;
  Quartiles start_goal_euclidean_m;  // start to the nearest view point of the first subtask's goals
  Quartiles storeys_per_scene;       // height clusters of starts and view points, 1 m apart
  double multi_storey_scene_share = 0.0;
  double one_storey_episode_share = 0.0;  // every subtask has a view point on the start's storey
  Quartiles image_frame_coverage;         // the image goals image subtasks show
  Quartiles view_points_per_instance;
  // with the scenes
  bool scenes_read = false;
  Quartiles objects_per_scene;        // annotated instances (semantic.txt)
  Quartiles rooms_per_scene;          // distinct regions of those instances
  Quartiles navigable_area_m2;        // of GOAT-Bench's navmesh
  Quartiles start_goal_geodesic_m;    // start to the nearest view point of the first subtask's goals
  size_t unreachable_first_goals = 0;  // episodes whose first goal the navmesh does not connect
  // fields the reader ignores (unmodelled_fields.hpp), over every file
  std::map<std::string, size_t> unmodelled_fields;
};

// Reads every GOAT-Bench episode file of `path` (a split folder or one file);
// with `scenes_dir` (the folder scene_id paths are relative to; "" for none)
// also the scenes. Throws stegnav::Error naming the file for an ObjectNav or
// unreadable file, or `path` when it holds no subtask.
SplitProfile profile_split(const std::string& path, const std::string& scenes_dir = "");

nlohmann::json to_json(const SplitProfile& profile);
// The two side by side, one row a quantity, as a Markdown table.
std::string compare_markdown(const SplitProfile& real, const SplitProfile& synth);

}  // namespace stegnav::dataset
