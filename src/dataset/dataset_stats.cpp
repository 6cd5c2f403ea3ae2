#include "stegnav/dataset/dataset_stats.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/strings.hpp"
#include "stegnav/dataset/goat_io.hpp"
#include "stegnav/dataset/split_layout.hpp"
#include "stegnav/dataset/text_file.hpp"

namespace stegnav::dataset {
namespace {

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Per-episode subtask counts into min, median and max.
void set_episode_lengths(const std::vector<double>& lengths, DatasetStats* stats) {
  if (lengths.empty()) return;
  stats->min_subtasks = static_cast<size_t>(*std::min_element(lengths.begin(), lengths.end()));
  stats->max_subtasks = static_cast<size_t>(*std::max_element(lengths.begin(), lengths.end()));
  stats->median_subtasks = median(lengths);
}

// The description and image facts of one subtask.
void add_goal_facts(const GoatFile& file, const GoatEpisode& episode, size_t t, std::vector<double>* words,
                    DatasetStats* stats) {
  const Subtask& task = episode.tasks[t];
  if (task.modality == Modality::object) return;
  const GoalInstance& instance = *accepted_instances(file, episode, t).front();
  if (task.modality == Modality::description) {
    words->push_back(static_cast<double>(word_count(instance.lang_desc)));
    return;
  }
  const ImageGoal& image = instance.image_goals[task.image_index];
  const bool first = stats->image_dimensions.empty();
  stats->min_image_hfov_deg = first ? image.hfov_deg : std::min(stats->min_image_hfov_deg, image.hfov_deg);
  stats->max_image_hfov_deg = first ? image.hfov_deg : std::max(stats->max_image_hfov_deg, image.hfov_deg);
  ++stats->image_dimensions[cat(image.width_px, "x", image.height_px)];
}

DatasetStats empty_stats(const char* format, size_t files) {
  DatasetStats stats;
  stats.format = format;
  stats.files = files;
  for (Modality m : kModalities) stats.per_modality[m] = 0;
  return stats;
}

}  // namespace

DatasetStats goat_stats(const std::vector<GoatFile>& files) {
  DatasetStats stats = empty_stats("goat", files.size());
  std::set<std::string> scenes;
  std::vector<double> lengths, words;
  for (const GoatFile& file : files) {
    for (const GoatEpisode& episode : file.episodes) {
      scenes.insert(episode.scene_id);
      ++stats.episodes;
      lengths.push_back(static_cast<double>(episode.tasks.size()));
      for (size_t t = 0; t < episode.tasks.size(); ++t) {
        ++stats.subtasks;
        ++stats.per_modality[episode.tasks[t].modality];
        ++stats.categories[episode.tasks[t].object_category];
        add_goal_facts(file, episode, t, &words, &stats);
      }
    }
  }
  stats.scenes = scenes.size();
  set_episode_lengths(lengths, &stats);
  stats.median_description_words = median(words);
  return stats;
}

DatasetStats objectnav_stats(const std::vector<ObjectNavFile>& files) {
  DatasetStats stats = empty_stats("objectnav", files.size());
  std::set<std::string> scenes;
  for (const ObjectNavFile& file : files) {
    for (const ObjectNavEpisode& episode : file.episodes) {
      scenes.insert(episode.scene_id);
      ++stats.episodes;
      ++stats.subtasks;
      ++stats.per_modality[Modality::object];
      ++stats.categories[episode.object_category];
    }
  }
  stats.scenes = scenes.size();
  if (stats.episodes > 0) {
    stats.min_subtasks = stats.max_subtasks = 1;
    stats.median_subtasks = 1.0;
  }
  return stats;
}

DatasetStats read_dataset_stats(const std::string& path) {
  std::vector<GoatFile> goat;
  std::vector<ObjectNavFile> objectnav;
  for (const std::string& file : episode_files(path)) {
    const nlohmann::json json = read_json_text_file(file);
    if (json.is_object() && json.contains("goals_by_category")) {
      objectnav.push_back(objectnav_from_json(json, file));
    } else if (json.is_object() && json.contains("goals")) {
      goat.push_back(goat_from_json(json, file));
    } else {
      throw Error(cat(file, ": neither a GOAT-Bench file (goals) nor an ObjectNav file (goals_by_category)"));
    }
  }
  if (!goat.empty() && !objectnav.empty()) {
    throw Error(cat(path, ": mixes GOAT-Bench and ObjectNav episode files"));
  }
  return goat.empty() ? objectnav_stats(objectnav) : goat_stats(goat);
}

nlohmann::json stats_to_json(const DatasetStats& stats) {
  nlohmann::json per_modality = nlohmann::json::object();
  for (const auto& [m, n] : stats.per_modality) per_modality[std::string(to_string(m))] = n;
  return {{"format", stats.format},
          {"files", stats.files},
          {"scenes", stats.scenes},
          {"episodes", stats.episodes},
          {"subtasks", stats.subtasks},
          {"per_modality", per_modality},
          {"subtasks_per_episode",
           {{"min", stats.min_subtasks}, {"median", stats.median_subtasks}, {"max", stats.max_subtasks}}},
          {"categories", stats.categories},
          {"median_description_words", stats.median_description_words},
          {"image_hfov_deg", {{"min", stats.min_image_hfov_deg}, {"max", stats.max_image_hfov_deg}}},
          {"image_dimensions", stats.image_dimensions}};
}

std::string format_stats(const DatasetStats& stats) {
  std::ostringstream out;
  out << "format: " << stats.format << " (" << stats.files << " files)\n"
      << "scenes: " << stats.scenes << "\nepisodes: " << stats.episodes << "\nsubtasks: " << stats.subtasks << "\n";
  for (const auto& [m, n] : stats.per_modality) {
    const double share = stats.subtasks == 0 ? 0.0 : 100.0 * n / stats.subtasks;
    out << "  " << to_string(m) << ": " << n << " (" << static_cast<int>(share + 0.5) << "%)\n";
  }
  out << "subtasks per episode: min " << stats.min_subtasks << ", median " << stats.median_subtasks << ", max "
      << stats.max_subtasks << "\n";
  if (stats.format == "goat") {
    out << "description words (median): " << stats.median_description_words << "\n";
    out << "image hfov: " << stats.min_image_hfov_deg << " to " << stats.max_image_hfov_deg << " deg\n";
  }
  out << "categories (" << stats.categories.size() << "):\n";
  for (const auto& [category, n] : stats.categories) out << "  " << category << ": " << n << "\n";
  return out.str();
}

}  // namespace stegnav::dataset
