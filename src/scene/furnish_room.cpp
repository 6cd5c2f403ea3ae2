#include "furnish_room.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

namespace stegnav::scene {
namespace {

std::vector<std::string> alternatives(const char* categories) {
  std::vector<std::string> out;
  std::stringstream in(categories == nullptr ? "" : categories);
  std::string part;
  while (std::getline(in, part, '|')) out.push_back(part);
  return out;
}

bool matches(const std::string& category, const char* categories) {
  const auto options = alternatives(categories);
  return std::find(options.begin(), options.end(), category) != options.end();
}

Vec2f turned(const CatalogItem& item, float yaw_deg) {
  const int quarter = static_cast<int>(std::lround(yaw_deg / 90.0f)) & 1;
  return quarter ? Vec2f(item.size_m.z(), item.size_m.x()) : Vec2f(item.size_m.x(), item.size_m.z());
}

Rect2 rect_around(const Vec2f& center, const Vec2f& size) {
  return {center.x() - 0.5f * size.x(), center.y() - 0.5f * size.y(), center.x() + 0.5f * size.x(),
          center.y() + 0.5f * size.y()};
}

bool inside(const Rect2& outer, const Rect2& r) {
  return r.x0 >= outer.x0 - 1e-4f && r.z0 >= outer.z0 - 1e-4f && r.x1 <= outer.x1 + 1e-4f && r.z1 <= outer.z1 + 1e-4f;
}

constexpr float kEyeHeight_m = 1.5f;   // centre height of hung pictures and mirrors
constexpr float kHangCeiling_m = 2.45f;  // hung objects stay below this
constexpr float kChairDepth_m = 0.5f;          // kept around a table for its chairs

}  // namespace

RoomFurnisher::RoomFurnisher(const FloorPlan& plan, const Room& room, const FurnitureCatalog& catalog,
                             const FurnishConfig& config, std::mt19937_64* rng, HouseLayout* layout)
    : room_(room), catalog_(catalog), config_(config), rng_(rng), layout_(layout) {
  const float half_wall = 0.5f * config.wall_thickness_m;
  interior_ = room.rect.inflated(-half_wall);
  for (const Door& door : plan.doors) {
    if (door.room_a != room.region_id && door.room_b != room.region_id) continue;
    const float along = 0.5f * door.width_m + 0.1f, across = config.door_clearance_m;
    keep_out_.push_back(door.along_x ? Rect2{door.center_xz.x() - along, door.center_xz.y() - across,
                                             door.center_xz.x() + along, door.center_xz.y() + across}
                                     : Rect2{door.center_xz.x() - across, door.center_xz.y() - along,
                                             door.center_xz.x() + across, door.center_xz.y() + along});
  }
}

float RoomFurnisher::yaw_for(Side side) {
  switch (side) {
    case north: return 0.0f;     // back to the wall at z0, front towards +z
    case south: return 180.0f;
    case west: return 90.0f;     // back to the wall at x0, front towards +x
    case east: return -90.0f;
  }
  return 0.0f;
}

bool RoomFurnisher::furnish() {
  const auto& rules = furniture_rules(room_.type);
  for (size_t i = 0; i < rules.size(); ++i) {
    apply(rules[i], i);
    if (i == 0 && rules[0].probability >= 1.0f && objects_.empty()) return false;
  }
  return true;
}

std::vector<const CatalogItem*> RoomFurnisher::candidates(const char* categories) {
  for (const std::string& category : alternatives(categories)) {
    auto items = catalog_.items_of(category);
    if (items.empty()) continue;
    std::shuffle(items.begin(), items.end(), *rng_);
    return items;
  }
  return {};
}

std::vector<int> RoomFurnisher::all_of(const char* categories) const {
  std::vector<int> out;
  for (int index : objects_) {
    if (matches(layout_->objects[index].item->category, categories)) out.push_back(index);
  }
  return out;
}

int RoomFurnisher::find_partner(const char* categories) const {
  for (auto it = objects_.rbegin(); it != objects_.rend(); ++it) {
    if (matches(layout_->objects[*it].item->category, categories)) return *it;
  }
  return -1;
}

bool RoomFurnisher::later_rule_surrounds(size_t rule_index, const std::string& category) const {
  const auto& rules = furniture_rules(room_.type);
  for (size_t i = rule_index + 1; i < rules.size(); ++i) {
    if (rules[i].placement == Placement::around && matches(category, rules[i].relation)) return true;
  }
  return false;
}

void RoomFurnisher::apply(const FurnitureRule& rule, size_t rule_index) {
  if (uniform(0.0f, 1.0f) >= rule.probability) return;
  const int count = std::uniform_int_distribution<int>(rule.min_count, rule.max_count)(*rng_);
  const int partner = rule.relation != nullptr ? find_partner(rule.relation) : -1;
  if (rule.relation != nullptr && partner < 0) return;  // nothing to relate to in this room
  // items in random order: when one does not fit, the next is tried; identical
  // copies all use the first item that fitted
  std::vector<const CatalogItem*> items = candidates(rule.categories);
  // what hangs has an elevation (a hanging towel, not a folded one); what
  // stands on a surface has none (a folded towel)
  const bool hang = rule.placement == Placement::hang;
  const auto on_wall = [](const CatalogItem* item) { return item->elevation_m > 0.5f; };
  const auto placed_otherwise = [&](const CatalogItem* item) { return on_wall(item) != hang; };
  if (std::any_of(items.begin(), items.end(), on_wall) && !std::all_of(items.begin(), items.end(), on_wall)) {
    items.erase(std::remove_if(items.begin(), items.end(), placed_otherwise), items.end());
  }
  if (items.empty()) return;

  if (rule.placement == Placement::on_surface || rule.placement == Placement::on_shelf ||
      rule.placement == Placement::on_seat) {
    apply_on_supports(rule, std::move(items), count);
    return;
  }
  int placed = 0;
  if (rule.placement == Placement::beside || rule.placement == Placement::around) {
    for (const CatalogItem* item : items) {
      placed = rule.placement == Placement::beside ? place_beside(*item, partner, count)
                                                   : place_around(*item, partner, count);
      if (placed > 0) break;
    }
  } else {
    for (int k = 0; k < count; ++k) {
      for (const CatalogItem* item : items) {
        if (place_one(rule, rule_index, *item, partner)) {
          ++placed;
          if (rule.identical) items = {item};
          break;
        }
      }
    }
  }
  layout_->dropped_items += count - placed;
}

bool RoomFurnisher::place_one(const FurnitureRule& rule, size_t rule_index, const CatalogItem& item, int partner) {
  switch (rule.placement) {
    case Placement::wall: return place_wall(item, -1, nullptr, nullptr);
    case Placement::center:
      // room for the chairs that will surround it, else at least a passage
      return (later_rule_surrounds(rule_index, item.category) && place_center(item, kChairDepth_m, false)) ||
             place_center(item, 0.0f, false);
    case Placement::rug: return place_center(item, 0.0f, true);
    case Placement::hang: return place_hang(item);
    case Placement::in_front: return place_in_front(item, partner);
    case Placement::facing: {
      const PlacedObject& p = layout_->objects[partner];
      const Side opposite = static_cast<Side>(side_of(p) ^ 1);
      const float along = (opposite == north || opposite == south) ? p.base_m.x() : p.base_m.z();
      return place_wall(item, -1, &opposite, &along) || place_wall(item, -1, nullptr, nullptr);
    }
    case Placement::beside:
    case Placement::around:
    case Placement::on_surface:
    case Placement::on_shelf:
    case Placement::on_seat: break;  // placed as a group in apply()
  }
  return false;
}

RoomFurnisher::Side RoomFurnisher::side_of(const PlacedObject& object) const {
  const float yaw = object.yaw_deg;
  if (std::fabs(yaw) < 1.0f) return north;
  if (std::fabs(std::fabs(yaw) - 180.0f) < 1.0f) return south;
  return yaw > 0 ? west : east;
}

Vec2f RoomFurnisher::against(Side side, float along, const Vec2f& size) const {
  switch (side) {
    case north: return {along, interior_.z0 + 0.5f * size.y()};
    case south: return {along, interior_.z1 - 0.5f * size.y()};
    case west: return {interior_.x0 + 0.5f * size.x(), along};
    case east: break;
  }
  return {interior_.x1 - 0.5f * size.x(), along};
}

int RoomFurnisher::touched_walls(const Rect2& f) const {
  constexpr float kTouch_m = 0.01f;
  return (std::fabs(f.z0 - interior_.z0) < kTouch_m ? 1 << north : 0) |
         (std::fabs(f.z1 - interior_.z1) < kTouch_m ? 1 << south : 0) |
         (std::fabs(f.x0 - interior_.x0) < kTouch_m ? 1 << west : 0) |
         (std::fabs(f.x1 - interior_.x1) < kTouch_m ? 1 << east : 0);
}

bool RoomFurnisher::floor_free(const Rect2& f, bool against_wall, int group) const {
  if (!inside(interior_, f)) return false;
  for (const Rect2& k : keep_out_) {
    if (f.overlaps(k)) return false;
  }
  const float half_passage = 0.5f * config_.passage_m;
  for (size_t i = 0; i < objects_.size(); ++i) {
    const PlacedObject& other = layout_->objects[objects_[i]];
    if (other.mount != Mount::floor) continue;
    const Rect2 o = other.footprint();
    // along one wall, wall pieces may stand side by side; across the room
    // they keep the passage between them (a hallway stays open)
    const bool tight = (group >= 0 && group_of_[i] == group) ||
                       (against_wall && other.against_wall && (touched_walls(f) & touched_walls(o)) != 0);
    if (tight ? f.overlaps(o) : f.inflated(half_passage).overlaps(o.inflated(half_passage))) return false;
  }
  return true;
}

int RoomFurnisher::add(const CatalogItem& item, const Vec3f& base, float yaw, Mount mount, int support,
                       bool against_wall, int group) {
  PlacedObject object;
  object.item = &item;
  object.region_id = room_.region_id;
  object.base_m = base;
  object.yaw_deg = yaw;
  object.mount = mount;
  object.support = support;
  object.against_wall = against_wall;
  if (item.primitive_fallback) ++layout_->primitive_fallbacks;
  layout_->objects.push_back(object);
  const int index = static_cast<int>(layout_->objects.size()) - 1;
  objects_.push_back(index);
  group_of_.push_back(group);
  return index;
}

bool RoomFurnisher::place_wall(const CatalogItem& item, int group, const Side* only_side, const float* along_hint) {
  for (int attempt = 0; attempt < config_.attempts_per_item; ++attempt) {
    const Side side = only_side != nullptr ? *only_side : static_cast<Side>(std::uniform_int_distribution<int>(0, 3)(*rng_));
    const float yaw = yaw_for(side);
    const Vec2f size = turned(item, yaw);
    const bool along_x = side == north || side == south;
    const float lo = (along_x ? interior_.x0 : interior_.z0) + 0.5f * (along_x ? size.x() : size.y());
    const float hi = (along_x ? interior_.x1 : interior_.z1) - 0.5f * (along_x ? size.x() : size.y());
    if (hi < lo) continue;
    float along = uniform(lo, hi);
    if (along_hint != nullptr && attempt < config_.attempts_per_item / 2) {
      along = std::clamp(*along_hint + uniform(-0.3f, 0.3f) * attempt / 4.0f, lo, hi);
    }
    const Vec2f center = against(side, along, size);
    if (!floor_free(rect_around(center, size), true, group)) continue;
    add(item, Vec3f(center.x(), 0.0f, center.y()), yaw, Mount::floor, -1, true, group);
    return true;
  }
  return false;
}

bool RoomFurnisher::place_center(const CatalogItem& item, float extra_margin, bool rug) {
  const float margin = (rug ? 0.3f : config_.passage_m) + extra_margin;
  const Rect2 area = interior_.inflated(-margin);
  for (int attempt = 0; attempt < config_.attempts_per_item; ++attempt) {
    const float yaw = 90.0f * std::uniform_int_distribution<int>(0, 1)(*rng_);
    const Vec2f size = turned(item, yaw);
    if (area.width_x() < size.x() || area.depth_z() < size.y()) continue;
    const Vec2f center(uniform(area.x0 + 0.5f * size.x(), area.x1 - 0.5f * size.x()),
                       uniform(area.z0 + 0.5f * size.y(), area.z1 - 0.5f * size.y()));
    const Rect2 f = rect_around(center, size);
    // a free-standing piece also keeps the passage to the chairs that will surround it
    if (!floor_free(extra_margin > 0 ? f.inflated(extra_margin) : f, false, -1)) continue;
    const int group = static_cast<int>(layout_->objects.size());
    add(item, Vec3f(center.x(), 0.0f, center.y()), yaw, Mount::floor, -1, false, group);
    return true;
  }
  return false;
}

bool RoomFurnisher::place_hang(const CatalogItem& item) {
  for (int attempt = 0; attempt < config_.attempts_per_item; ++attempt) {
    const Side side = static_cast<Side>(std::uniform_int_distribution<int>(0, 3)(*rng_));
    const float yaw = yaw_for(side);
    const Vec2f size = turned(item, yaw);
    const bool along_x = side == north || side == south;
    const float half_len = 0.5f * (along_x ? size.x() : size.y());
    const float lo = (along_x ? interior_.x0 : interior_.z0) + half_len + 0.1f;
    const float hi = (along_x ? interior_.x1 : interior_.z1) - half_len - 0.1f;
    if (hi < lo) continue;
    const float along = uniform(lo, hi);
    const Vec2f center = against(side, along, size);
    const Rect2 f = rect_around(center, size);
    const float height = item.size_m.y();
    float base_y = item.elevation_m > 0.5f ? item.elevation_m : kEyeHeight_m - 0.5f * height;
    base_y = std::min(base_y, kHangCeiling_m - height);
    if (base_y < 0.9f) continue;  // too tall to hang
    bool free = std::none_of(keep_out_.begin(), keep_out_.end(), [&](const Rect2& k) { return f.overlaps(k); });
    for (int index : objects_) {
      const PlacedObject& other = layout_->objects[index];
      if (!free) break;
      const Box3f b = other.bounds_m();
      const bool vertical_overlap = b.max_m.y() > base_y && b.min_m.y() < base_y + height;
      if (vertical_overlap && f.overlaps(other.footprint())) free = false;
    }
    if (!free) continue;
    add(item, Vec3f(center.x(), base_y, center.y()), yaw, Mount::wall, -1, true, -1);
    return true;
  }
  return false;
}

int RoomFurnisher::place_beside(const CatalogItem& item, int partner, int count) {
  const PlacedObject p = layout_->objects[partner];
  const Side side = side_of(p);
  const bool along_x = side == north || side == south;
  const Rect2 pf = p.footprint();
  const Vec2f size = turned(item, p.yaw_deg);
  const float half = 0.5f * (along_x ? size.x() : size.y());
  const float offsets[2] = {(along_x ? pf.x0 : pf.z0) - 0.05f - half, (along_x ? pf.x1 : pf.z1) + 0.05f + half};
  const int group = partner;
  // group the partner with what goes beside it
  for (size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i] == partner) group_of_[i] = group;
  }
  int placed = 0;
  const int first = count == 1 ? std::uniform_int_distribution<int>(0, 1)(*rng_) : 0;
  for (int k = 0; k < count && k < 2; ++k) {
    const float along = offsets[(first + k) % 2];
    const Vec2f center = against(side, along, size);
    if (!floor_free(rect_around(center, size), true, group)) continue;
    add(item, Vec3f(center.x(), 0.0f, center.y()), p.yaw_deg, Mount::floor, -1, true, group);
    ++placed;
  }
  return placed;
}

int RoomFurnisher::place_around(const CatalogItem& item, int partner, int count) {
  const PlacedObject t = layout_->objects[partner];
  const Rect2 tf = t.footprint();
  const bool long_x = tf.width_x() >= tf.depth_z();
  const int group = partner;
  for (size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i] == partner) group_of_[i] = group;
  }
  // the chair faces the table: its front (+z in its frame) towards the table
  // centre, from side 0 (-z), 1 (+z), 2 (-x) or 3 (+x), at `along` in [0, 1]
  // of the table's edge
  int placed = 0;
  const auto chair_at = [&](int side, float along) {
    static const float kYaw[4] = {0.0f, 180.0f, 90.0f, -90.0f};
    const float yaw = kYaw[side];
    const Vec2f size = turned(item, yaw);
    Vec2f center;
    switch (side) {
      case 0: center = {tf.x0 + along * tf.width_x(), tf.z0 - 0.5f * size.y()}; break;
      case 1: center = {tf.x0 + along * tf.width_x(), tf.z1 + 0.5f * size.y()}; break;
      case 2: center = {tf.x0 - 0.5f * size.x(), tf.z0 + along * tf.depth_z()}; break;
      default: center = {tf.x1 + 0.5f * size.x(), tf.z0 + along * tf.depth_z()}; break;
    }
    if (!floor_free(rect_around(center, size), false, group)) return;
    add(item, Vec3f(center.x(), 0.0f, center.y()), yaw, Mount::floor, -1, false, group);
    ++placed;
  };
  // chairs on the two long sides, alternating, evenly spaced along each
  const float long_len = long_x ? tf.width_x() : tf.depth_z();
  const int per_side = std::clamp(static_cast<int>(long_len / 0.6f), 1, 3);
  const int long_sides[2] = {long_x ? 0 : 2, long_x ? 1 : 3};
  const int short_sides[2] = {long_x ? 2 : 0, long_x ? 3 : 1};
  const int on_long = std::min(count, 2 * per_side);
  for (int side = 0; side < 2; ++side) {
    const int on_side = (on_long - side + 1) / 2;
    for (int k = 0; k < on_side; ++k) chair_at(long_sides[side], (k + 1.0f) / (on_side + 1.0f));
  }
  // the rest at the two ends, one each
  for (int end = 0; end < 2 && on_long + end < count; ++end) chair_at(short_sides[end], 0.5f);
  return placed;
}

bool RoomFurnisher::place_in_front(const CatalogItem& item, int partner) {
  const PlacedObject d = layout_->objects[partner];
  const float yaw = d.yaw_deg + 180.0f;  // faces the desk
  const Vec2f size = turned(item, yaw);
  const Rect2 df = d.footprint();
  Vec2f center = df.center();
  switch (side_of(d)) {
    case north: center.y() = df.z1 + 0.5f * size.y(); break;
    case south: center.y() = df.z0 - 0.5f * size.y(); break;
    case west: center.x() = df.x1 + 0.5f * size.x(); break;
    case east: center.x() = df.x0 - 0.5f * size.x(); break;
  }
  const int group = partner;
  for (size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i] == partner) group_of_[i] = group;
  }
  if (!floor_free(rect_around(center, size), false, group)) return false;
  add(item, Vec3f(center.x(), 0.0f, center.y()), std::remainder(yaw, 360.0f), Mount::floor, -1, false, group);
  return true;
}

}  // namespace stegnav::scene
