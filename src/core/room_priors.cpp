#include "stegnav/core/room_priors.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace stegnav {

double RoomPriors::weight(const std::string& room_type, const std::string& category) const {
  const auto type = weights.find(room_type);
  if (type == weights.end()) return 0.0;
  auto entry = type->second.find(category);
  if (entry == type->second.end()) {
    // categories are HM3D's raw names ("coffee table"), the file may spell them coffee_table
    std::string spelled = category;
    std::replace(spelled.begin(), spelled.end(), ' ', '_');
    entry = type->second.find(spelled);
  }
  return entry == type->second.end() ? 0.0 : entry->second;
}

double RoomPriors::score(const std::string& room_type, const std::vector<std::string>& categories) const {
  double sum = 0.0;
  for (const std::string& category : categories) sum += weight(room_type, category);
  return sum;
}

std::optional<std::string> RoomPriors::best_room_type(const std::vector<std::string>& categories) const {
  // weights is ordered by name, so a strict > keeps the first of equal scores
  const std::string* best = nullptr;
  double best_score = 0.0;
  for (const auto& [type, table] : weights) {
    const double s = score(type, categories);
    if (best == nullptr || s > best_score) {
      best = &type;
      best_score = s;
    }
  }
  if (best == nullptr || best_score < min_score) return std::nullopt;
  return *best;
}

RoomPriors read_room_priors(JsonFields fields) {
  RoomPriors priors;
  std::string description;
  fields.read("description", &description);
  fields.read("min_score", &priors.min_score, [](double v) { return v > 0.0; }, "> 0");
  if (!fields.has("room_types")) throw Error(cat(fields.where("room_types"), ": missing"));
  nlohmann::json raw;
  fields.read("room_types", &raw);
  JsonFields types = fields.object("room_types");
  for (auto type = raw.begin(); type != raw.end(); ++type) {
    JsonFields table = types.object(type.key().c_str());
    for (auto entry = type->begin(); entry != type->end(); ++entry) {
      double w = 0.0;
      table.read(entry.key().c_str(), &w, [](double v) { return v >= 0.0 && v <= 1.0; }, "in [0, 1]");
      priors.weights[type.key()][entry.key()] = w;
    }
    if (type->empty()) throw Error(cat(types.where(type.key()), ": no categories"));
    table.finish();
  }
  types.finish();
  if (priors.weights.empty()) throw Error(cat(fields.where("room_types"), ": no room types"));
  fields.finish();
  return priors;
}

RoomPriors read_room_priors_file(const std::string& path) {
  const nlohmann::json file = read_json_file(path);
  return read_room_priors(JsonFields(file, path));
}

}  // namespace stegnav
