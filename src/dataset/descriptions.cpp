// Language goals from the scene's geometry, seen from the goal's view point.
#include "stegnav/dataset/descriptions.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace stegnav::dataset {
namespace {

std::string spoken(std::string category) {
  std::replace(category.begin(), category.end(), '_', ' ');
  return category;
}

float gap_m(const Box3f& a, const Box3f& b) {
  const Vec3f d = (a.min_m - b.max_m).cwiseMax(b.min_m - a.max_m).cwiseMax(Vec3f::Zero());
  return d.norm();
}

bool footprints_overlap(const Box3f& a, const Box3f& b) {
  return a.min_m.x() < b.max_m.x() && b.min_m.x() < a.max_m.x() && a.min_m.z() < b.max_m.z() &&
         b.min_m.z() < a.max_m.z();
}

float volume(const Box3f& b) {
  const Vec3f s = b.size_m();
  return s.x() * s.y() * s.z();
}

// The neighbour's relation to the target, in the view from eye.
std::string relation_of(const scene::ObjectInfo& target, const scene::ObjectInfo& other, const Vec3f& eye_m, float gap) {
  if (target.on.id == other.id && target.mount == "surface") return "on";
  if (other.on.id == target.id && other.mount == "surface") return "below";
  const Box3f& t = target.bounds_m;
  const Box3f& o = other.bounds_m;
  if (footprints_overlap(t, o)) {
    if (o.min_m.y() >= t.max_m.y() - 0.05f) return "below";
    if (o.max_m.y() <= t.min_m.y() + 0.05f) return "above";
  }
  const Vec3f c = t.center_m(), n = o.center_m();
  Vec2f forward(c.x() - eye_m.x(), c.z() - eye_m.z());
  if (forward.norm() < 1e-3f) forward = Vec2f(0.0f, -1.0f);
  forward.normalize();
  const Vec2f right(-forward.y(), forward.x());  // forward x up, in (x, z)
  const Vec2f d(n.x() - c.x(), n.z() - c.z());
  const float across = d.dot(right), along = d.dot(forward);
  if (std::fabs(across) >= 0.3f && std::fabs(across) >= 0.6f * std::fabs(along)) {
    return across > 0.0f ? "left of" : "right of";  // the neighbour is on the right: the target is left of it
  }
  if (std::fabs(along) >= 0.4f) return along > 0.0f ? "in front of" : "behind";
  return gap <= kNextToGap_m ? "next to" : "near";
}

// Whether `object` has a neighbour that could be this relation's (direction
// words aside: see the header).
bool has_related(const scene::SceneInfo& info, const scene::ObjectInfo& object, const SpatialRelation& relation) {
  if (relation.relation == "on") return object.on.category == relation.category && object.mount == "surface";
  for (const scene::ObjectInfo& other : info.objects) {
    if (other.id == object.id || other.category != relation.category || other.region_id != object.region_id) continue;
    if (gap_m(object.bounds_m, other.bounds_m) <= kNearGap_m) return true;
  }
  return false;
}

size_t rivals(const scene::SceneInfo& info, const scene::ObjectInfo& target, const DescriptionFacts& facts) {
  size_t count = 0;
  for (const scene::ObjectInfo& other : info.objects) {
    if (other.id != target.id && matches(info, other, facts)) ++count;
  }
  return count;
}

bool chance(std::mt19937_64* rng, double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(*rng) < p; }

size_t pick_index(std::mt19937_64* rng, size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(*rng); }

std::string relation_phrase(const SpatialRelation& r, const std::string& target_category, std::mt19937_64* rng) {
  const std::string what = (r.category == target_category ? "another " : "the ") + spoken(r.category);
  auto one_of = [&](std::initializer_list<const char*> options) {
    return std::string(*(options.begin() + pick_index(rng, options.size())));
  };
  if (r.relation == "on") return one_of({"on ", "on top of "}) + what;
  if (r.relation == "below") return one_of({"below ", "under "}) + what;
  if (r.relation == "above") return "above " + what;
  // a side or depth is said as such at GOAT-Bench's rate, else as nearness
  const bool sided = r.relation == "left of" || r.relation == "right of" || r.relation == "in front of" ||
                     r.relation == "behind";
  if (!sided || chance(rng, kDirectionRate)) {
    if (r.relation == "left of") return one_of({"to the left of ", "on the left side of "}) + what;
    if (r.relation == "right of") return one_of({"to the right of ", "on the right side of "}) + what;
    if (r.relation == "in front of") return "in front of " + what;
    if (r.relation == "behind") return "behind " + what;
  }
  if (r.gap_m <= kNextToGap_m) return one_of({"next to ", "beside "}) + what;
  return one_of({"near ", "close to "}) + what;
}

std::string joined(const std::vector<std::string>& parts) {
  std::string text;
  for (size_t i = 0; i < parts.size(); ++i) {
    text += i == 0 ? "" : (i + 1 == parts.size() ? " and " : ", ");
    text += parts[i];
  }
  return text;
}

}  // namespace

std::vector<SpatialRelation> spatial_relations(const scene::SceneInfo& info, const scene::ObjectInfo& target,
                                               const Vec3f& eye_m) {
  std::vector<std::pair<float, const scene::ObjectInfo*>> near;
  for (const scene::ObjectInfo& other : info.objects) {
    if (other.id == target.id || other.region_id != target.region_id) continue;
    const float gap = gap_m(target.bounds_m, other.bounds_m);
    if (gap <= kNearGap_m) near.emplace_back(gap, &other);
  }
  // the support first, then by gap (to 5 cm), larger objects first among equals, then id
  auto rank = [&](const std::pair<float, const scene::ObjectInfo*>& e) {
    return std::make_tuple(e.second->id == target.on.id ? 0 : 1, std::lround(e.first / 0.05f),
                           -volume(e.second->bounds_m), e.second->id);
  };
  std::sort(near.begin(), near.end(), [&](const auto& a, const auto& b) { return rank(a) < rank(b); });
  std::vector<SpatialRelation> out;
  for (const auto& [gap, other] : near) {
    out.push_back({relation_of(target, *other, eye_m, gap), other->id, other->category, gap});
  }
  return out;
}

bool matches(const scene::SceneInfo& info, const scene::ObjectInfo& object, const DescriptionFacts& facts) {
  if (object.category != facts.category) return false;
  if (!facts.color.empty() && object.color != facts.color) return false;
  if (!facts.room_type.empty() && object.room_type != facts.room_type) return false;
  for (const SpatialRelation& relation : facts.relations) {
    if (!has_related(info, object, relation)) return false;
  }
  return true;
}

std::vector<std::uint32_t> matching_objects(const scene::SceneInfo& info, const DescriptionFacts& facts) {
  std::vector<std::uint32_t> ids;
  for (const scene::ObjectInfo& object : info.objects) {
    if (matches(info, object, facts)) ids.push_back(object.id);
  }
  return ids;
}

std::optional<DescriptionFacts> describe(const scene::SceneInfo& info, const scene::ObjectInfo& target,
                                         const Vec3f& eye_m, std::mt19937_64* rng) {
  // what is said anyway: the colour and room at the real rates, one to three relations
  const bool say_color = chance(rng, kColorRate);
  const bool say_room = chance(rng, kRoomRate);
  static const std::vector<double> kRelationCounts = {0.3, 0.5, 0.2};  // 1, 2, 3 relations
  const size_t guide = 1 + std::discrete_distribution<size_t>(kRelationCounts.begin(), kRelationCounts.end())(*rng);

  std::vector<SpatialRelation> candidates;
  std::set<std::string> seen;
  for (const SpatialRelation& r : spatial_relations(info, target, eye_m)) {
    if (seen.insert(r.category).second) candidates.push_back(r);
  }
  DescriptionFacts facts;
  facts.category = target.category;
  if (say_color) facts.color = target.color;
  if (say_room) facts.room_type = target.room_type;
  size_t left = rivals(info, target, facts);
  for (const SpatialRelation& r : candidates) {
    if (facts.relations.size() >= kMaxRelations) break;
    DescriptionFacts more = facts;
    more.relations.push_back(r);
    const size_t after = rivals(info, target, more);
    // GOAT-Bench's annotators seldom say what a thing stands on unless it tells
    const bool guides = facts.relations.size() < guide && (r.relation != "on" || chance(rng, kOnRate));
    if (guides || after < left) {
      facts = std::move(more);
      left = after;
    }
  }
  auto add_if_it_tells = [&](std::string DescriptionFacts::*field, const std::string& value) {
    if (left == 0 || value.empty() || !(facts.*field).empty()) return;
    DescriptionFacts more = facts;
    more.*field = value;
    const size_t after = rivals(info, target, more);
    if (after < left) {
      facts = std::move(more);
      left = after;
    }
  };
  add_if_it_tells(&DescriptionFacts::color, target.color);
  add_if_it_tells(&DescriptionFacts::room_type, target.room_type);
  if (left > 0) return std::nullopt;
  return facts;
}

std::string description_text(const DescriptionFacts& facts, std::mt19937_64* rng) {
  const std::string category = spoken(facts.category);
  const std::string head = (facts.color.empty() ? "" : facts.color + " ") + category;
  std::vector<std::string> parts;
  for (const SpatialRelation& r : facts.relations) parts.push_back(relation_phrase(r, facts.category, rng));
  const std::string relations = joined(parts);
  const std::string room = facts.room_type;
  const bool has = !relations.empty();
  switch (pick_index(rng, 5)) {
    case 0:
      return head + (room.empty() ? "" : " in the " + room) + (has ? " located " + relations : "") + ".";
    case 1:
      return "the " + head + (room.empty() ? "" : " in the " + room) + "." + (has ? " it is located " + relations + "." : "");
    case 2:
      return head + (has ? " " + relations : "") + (room.empty() ? "" : ", in the " + room) + ".";
    case 3:
      return (room.empty() ? "" : "the " + room + ". ") + "find the " + head + (has ? " " + relations : "") + ".";
    default:
      return head + (room.empty() ? "" : " in the " + room) + "." + (has ? " the " + category + " is " + relations + "." : "");
  }
}

}  // namespace stegnav::dataset
