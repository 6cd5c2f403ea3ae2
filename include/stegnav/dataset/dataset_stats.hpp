#pragma once
// What `stegnav dataset stats` reports about a split or one episode file,
// GOAT-Bench or ObjectNav (told apart by their keys: `goals` or
// `goals_by_category`). Needs only the episode files, never the scenes.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/dataset/goat_episode.hpp"
#include "stegnav/dataset/objectnav_episode.hpp"

namespace stegnav::dataset {

struct DatasetStats {
  std::string format;           // "goat" or "objectnav"
  size_t files = 0;
  size_t scenes = 0;            // distinct scene ids
  size_t episodes = 0;
  size_t subtasks = 0;          // an ObjectNav episode is one (object) subtask
  std::map<Modality, size_t> per_modality;  // every modality listed, 0 when absent
  size_t min_subtasks = 0, max_subtasks = 0;  // per episode
  double median_subtasks = 0.0;
  std::map<std::string, size_t> categories;   // subtasks per target category
  // over description subtasks: words of the named instance's lang_desc
  double median_description_words = 0.0;
  // over image subtasks: the image goals they show
  double min_image_hfov_deg = 0.0, max_image_hfov_deg = 0.0;
  std::map<std::string, size_t> image_dimensions;  // "512x512" -> subtasks
};

DatasetStats goat_stats(const std::vector<GoatFile>& files);
DatasetStats objectnav_stats(const std::vector<ObjectNavFile>& files);
// Reads every episode file of `path` (split_layout.hpp: a split folder or
// one file); throws naming the file whose format is neither, or mixed formats.
DatasetStats read_dataset_stats(const std::string& path);

nlohmann::json stats_to_json(const DatasetStats& stats);
std::string format_stats(const DatasetStats& stats);  // several readable lines

}  // namespace stegnav::dataset
