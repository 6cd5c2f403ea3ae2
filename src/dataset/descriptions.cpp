#include "stegnav/dataset/descriptions.hpp"

#include <algorithm>

namespace stegnav::dataset {
namespace {

constexpr size_t kGuideNeighbours = 2;

std::string spoken(std::string category) {
  std::replace(category.begin(), category.end(), '_', ' ');
  return category;
}

// Every listed neighbour category matched by a distinct neighbour of the object.
bool has_neighbours(const scene::ObjectInfo& object, const std::vector<std::string>& wanted) {
  std::vector<bool> used(object.next_to.size(), false);
  for (const std::string& category : wanted) {
    bool found = false;
    for (size_t i = 0; i < object.next_to.size() && !found; ++i) {
      if (!used[i] && object.next_to[i].category == category) {
        used[i] = true;
        found = true;
      }
    }
    if (!found) return false;
  }
  return true;
}

// The other objects of the category still matching `facts`.
size_t rivals(const scene::SceneInfo& info, const scene::ObjectInfo& object, const DescriptionFacts& facts) {
  size_t count = 0;
  for (const scene::ObjectInfo& other : info.objects) {
    if (other.id != object.id && matches(other, facts)) ++count;
  }
  return count;
}

std::string support_phrase(const std::string& on) {
  if (on == "floor") return "standing on the floor";
  if (on == "wall") return "hanging on the wall";
  return "on the " + spoken(on);
}

}  // namespace

bool matches(const scene::ObjectInfo& object, const DescriptionFacts& facts) {
  if (object.category != facts.category) return false;
  if (!facts.color.empty() && object.color != facts.color) return false;
  if (!facts.room_type.empty() && object.room_type != facts.room_type) return false;
  if (!facts.on_category.empty() && object.on.category != facts.on_category) return false;
  return has_neighbours(object, facts.next_to);
}

std::vector<std::uint32_t> matching_objects(const scene::SceneInfo& info, const DescriptionFacts& facts) {
  std::vector<std::uint32_t> ids;
  for (const scene::ObjectInfo& object : info.objects) {
    if (matches(object, facts)) ids.push_back(object.id);
  }
  return ids;
}

std::optional<DescriptionFacts> describe(const scene::SceneInfo& info, const scene::ObjectInfo& object) {
  DescriptionFacts facts;
  facts.category = object.category;
  facts.color = object.color;
  facts.room_type = object.room_type;
  size_t left = rivals(info, object, facts);
  // what it stands on, then its neighbours (nearest first), when they help
  if (left > 0 && !object.on.category.empty()) {
    DescriptionFacts more = facts;
    more.on_category = object.on.category;
    const size_t after = rivals(info, object, more);
    if (after < left) {
      facts = more;
      left = after;
    }
  }
  for (size_t i = 0; i < object.next_to.size() && left > 0; ++i) {
    DescriptionFacts more = facts;
    more.next_to.push_back(object.next_to[i].category);
    const size_t after = rivals(info, object, more);
    if (after < left) {
      facts = more;
      left = after;
    }
  }
  if (left > 0) return std::nullopt;
  // up to kGuideNeighbours neighbours to find it by, as GOAT-Bench's
  // descriptions give (true of the object, so it stays unique)
  for (const scene::ObjectRef& neighbour : object.next_to) {
    if (facts.next_to.size() >= kGuideNeighbours) break;
    const auto& listed = facts.next_to;
    if (std::find(listed.begin(), listed.end(), neighbour.category) != listed.end()) continue;
    DescriptionFacts more = facts;
    more.next_to.push_back(neighbour.category);
    if (has_neighbours(object, more.next_to)) facts = more;
  }
  return facts;
}

std::string description_text(const DescriptionFacts& facts) {
  std::string text = "the ";
  if (!facts.color.empty()) text += facts.color + " ";
  text += spoken(facts.category);
  if (!facts.room_type.empty()) text += " in the " + facts.room_type;
  if (!facts.on_category.empty()) text += ", " + support_phrase(facts.on_category);
  for (size_t i = 0; i < facts.next_to.size(); ++i) {
    const bool same = facts.next_to[i] == facts.category;
    text += i == 0 ? ", next to " : (i + 1 == facts.next_to.size() ? " and " : ", ");
    text += (same ? "another " : "the ") + spoken(facts.next_to[i]);
  }
  return text;
}

}  // namespace stegnav::dataset
