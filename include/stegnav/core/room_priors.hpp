#pragma once
// Priors linking object categories to room types, read from a data file
// (configs/priors/room_categories.json), so that the agent's room labels and
// the offline VLM reasoner share one table and neither reads the scene
// generator's code:
//
//   { "description": "...",
//     "min_score": 0.8,
//     "room_types": { "bedroom": { "bed": 1.0, "nightstand": 0.9, ... }, ... } }
//
// A weight in [0, 1] says how much one object of the category points to the
// room type. The score of a room type for a multiset of categories is the sum
// of their weights; the best type wins when its score reaches min_score.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "stegnav/core/json_fields.hpp"

namespace stegnav {

struct RoomPriors {
  // room type -> {category -> weight in [0, 1]}; categories absent weigh 0
  std::map<std::string, std::map<std::string, double>> weights;
  // the best score below this gives no room type (the caller's fallback label)
  double min_score = 0.8;

  // Weight of `category` in `room_type` (0 when either is unknown); a
  // category with spaces ("coffee table") also finds the file's coffee_table.
  double weight(const std::string& room_type, const std::string& category) const;
  // Score of `room_type` for the categories (each occurrence counts).
  double score(const std::string& room_type, const std::vector<std::string>& categories) const;
  // The room type of highest score (ties: the first by name), or nothing
  // when no type reaches min_score.
  std::optional<std::string> best_room_type(const std::vector<std::string>& categories) const;
};

// Strict: an unknown field, a weight outside [0, 1] or an empty table is a
// stegnav::Error naming the file and the field.
RoomPriors read_room_priors(JsonFields fields);
RoomPriors read_room_priors_file(const std::string& path);

}  // namespace stegnav
