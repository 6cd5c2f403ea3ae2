#include "stegnav/dataset/ids.hpp"

#include "stegnav/core/error.hpp"

namespace stegnav::dataset {

GoalObjectId goal_object_id(const std::string& category, std::uint32_t semantic_id) {
  return GoalObjectId(cat(category, "_", semantic_id));
}

std::optional<std::uint32_t> semantic_id_of(const GoalObjectId& id) {
  const std::string& text = id.str();
  const size_t underscore = text.rfind('_');
  if (underscore == std::string::npos || underscore + 1 == text.size()) return std::nullopt;
  std::uint64_t value = 0;
  for (size_t i = underscore + 1; i < text.size(); ++i) {
    if (text[i] < '0' || text[i] > '9') return std::nullopt;
    value = value * 10 + static_cast<std::uint64_t>(text[i] - '0');
    if (value > 0xFFFFFFFFull) return std::nullopt;
  }
  return static_cast<std::uint32_t>(value);
}

}  // namespace stegnav::dataset
