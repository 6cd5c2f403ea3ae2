#pragma once
// Strong ids of the episode files. An episode id, a goal's object id
// ("chair_12", as GOAT-Bench writes it) and a scene's semantic instance id
// (12, an integer of semantic.txt) name different things; the types keep
// them apart and the conversions below are explicit.
#include <cstdint>
#include <optional>
#include <string>

namespace stegnav::dataset {

template <typename Tag>
class StringId {
 public:
  StringId() = default;
  explicit StringId(std::string value) : value_(std::move(value)) {}
  const std::string& str() const { return value_; }
  bool empty() const { return value_.empty(); }
  bool operator==(const StringId& other) const { return value_ == other.value_; }
  bool operator!=(const StringId& other) const { return value_ != other.value_; }
  bool operator<(const StringId& other) const { return value_ < other.value_; }

 private:
  std::string value_;
};

// An episode's id; GOAT-Bench writes integers, habitat-lab strings: both are
// read, and kept as text.
using EpisodeId = StringId<struct EpisodeIdTag>;
// A goal instance's object_id: "<name>_<semantic id>", e.g. "chair_12" or
// "coffee machine_330" (the name is HM3D's raw label, not always the category:
// "painting_3" is a goal of category "picture").
using GoalObjectId = StringId<struct GoalObjectIdTag>;

// "<category>_<id>", as the generator names its goals.
GoalObjectId goal_object_id(const std::string& category, std::uint32_t semantic_id);
// The semantic id after the last '_', nullopt when there is none.
std::optional<std::uint32_t> semantic_id_of(const GoalObjectId& id);

}  // namespace stegnav::dataset
