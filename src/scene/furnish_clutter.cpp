// The small objects of a room: on the tops of furniture, in rows on shelves,
// pillows on seats and beds (the RoomFurnisher's clutter placements).
#include <algorithm>
#include <cmath>

#include "furnish_room.hpp"

namespace stegnav::scene {
namespace {

constexpr float kMaxOnSurfaceHeight_m = 0.9f;  // no floor lamp on a nightstand
constexpr float kMaxStackTop_m = 2.3f;         // nothing stands higher (a box on a wardrobe)
constexpr float kSurfaceGap_m = 0.03f;         // kept between the objects on one top
constexpr float kShelfBoard_m = 0.02f;         // open cases' board thickness (primitive_builder.cpp)
constexpr float kSeatBack_m = 0.2f;            // depth of a sofa's back cushion
constexpr float kSeatArm_m = 0.16f;            // width of a sofa's arm

// Width along x and depth along z of an item turned by a multiple of 90 degrees.
Vec2f turned_by(const CatalogItem& item, float yaw_deg) {
  const int quarter = static_cast<int>(std::lround(yaw_deg / 90.0f)) & 1;
  return quarter ? Vec2f(item.size_m.z(), item.size_m.x()) : Vec2f(item.size_m.x(), item.size_m.z());
}

Rect2 rect_at(const Vec2f& center, const Vec2f& size) {
  return {center.x() - 0.5f * size.x(), center.y() - 0.5f * size.y(), center.x() + 0.5f * size.x(),
          center.y() + 0.5f * size.y()};
}

// A point of an object's own frame (x right, z front, from its base centre)
// in the world's x-z plane.
Vec2f world_of(const PlacedObject& object, const Vec2f& local) {
  const float yaw = object.yaw_deg * static_cast<float>(kPi) / 180.0f;
  const float c = std::cos(yaw), s = std::sin(yaw);
  return {object.base_m.x() + c * local.x() + s * local.y(), object.base_m.z() - s * local.x() + c * local.y()};
}

}  // namespace

void RoomFurnisher::apply_on_supports(const FurnitureRule& rule, std::vector<const CatalogItem*> items, int count) {
  std::vector<int> supports = all_of(rule.relation);
  if (rule.placement == Placement::on_surface) {
    // each of the count on a random support that has room for it
    int placed = 0;
    for (int k = 0; k < count; ++k) {
      std::shuffle(supports.begin(), supports.end(), *rng_);
      const CatalogItem* fitted = nullptr;
      for (const CatalogItem* item : items) {
        for (int support : supports) {
          if (place_surface(*item, support)) {
            fitted = item;
            break;
          }
        }
        if (fitted != nullptr) break;
      }
      if (fitted == nullptr) continue;
      ++placed;
      if (rule.identical) items = {fitted};
    }
    layout_->dropped_items += count - placed;
    return;
  }
  // on_shelf, on_seat: the rule applies to each support (the first has passed its draw)
  for (size_t s = 0; s < supports.size(); ++s) {
    int n = count;
    if (s > 0) {
      if (uniform(0.0f, 1.0f) >= rule.probability) continue;
      n = std::uniform_int_distribution<int>(rule.min_count, rule.max_count)(*rng_);
    }
    const int placed = rule.placement == Placement::on_shelf ? place_shelf_row(items, supports[s], n)
                                                              : place_pillows(items, supports[s], n);
    layout_->dropped_items += n - placed;
  }
}

bool RoomFurnisher::box_free(const Box3f& box, int support) const {
  constexpr float kTouch_m = 0.002f;  // boxes may touch
  for (int index : objects_) {
    if (index == support) continue;
    const Box3f other = layout_->objects[index].bounds_m();
    const bool apart = box.max_m.x() - kTouch_m <= other.min_m.x() || other.max_m.x() - kTouch_m <= box.min_m.x() ||
                       box.max_m.y() - kTouch_m <= other.min_m.y() || other.max_m.y() - kTouch_m <= box.min_m.y() ||
                       box.max_m.z() - kTouch_m <= other.min_m.z() || other.max_m.z() - kTouch_m <= box.min_m.z();
    if (!apart) return false;
  }
  return true;
}

bool RoomFurnisher::side_by_side(int support, const Rect2& f) const {
  const PlacedObject& base = layout_->objects[support];
  const Side side = side_of(base);
  const bool along_x = side == north || side == south;
  for (int index : objects_) {
    const PlacedObject& other = layout_->objects[index];
    if (other.support != support) continue;
    const Rect2 o = other.footprint();
    const bool overlap = along_x ? (f.x0 < o.x1 && o.x0 < f.x1) : (f.z0 < o.z1 && o.z0 < f.z1);
    if (overlap) return false;
  }
  return true;
}

bool RoomFurnisher::place_surface(const CatalogItem& item, int support) {
  const PlacedObject base = layout_->objects[support];
  if (item.size_m.y() > kMaxOnSurfaceHeight_m) return false;
  const Rect2 top = base.footprint().inflated(-0.02f);
  const float top_y = base.bounds_m().max_m.y();
  if (top_y + item.size_m.y() > kMaxStackTop_m) return false;
  const float yaw = base.yaw_deg;
  const Vec2f size = turned_by(item, yaw);
  if (top.width_x() < size.x() || top.depth_z() < size.y()) return false;
  for (int attempt = 0; attempt < config_.attempts_per_item; ++attempt) {
    const Vec2f center(uniform(top.x0 + 0.5f * size.x(), top.x1 - 0.5f * size.x()),
                       uniform(top.z0 + 0.5f * size.y(), top.z1 - 0.5f * size.y()));
    const Rect2 f = rect_at(center, size);
    const bool spaced = std::none_of(objects_.begin(), objects_.end(), [&](int index) {
      const PlacedObject& other = layout_->objects[index];
      return other.support == support && f.inflated(kSurfaceGap_m).overlaps(other.footprint());
    });
    if (!spaced) continue;
    // against a wall, one behind another would be hidden from the room
    if (base.against_wall && !side_by_side(support, f)) continue;
    Box3f box;
    box.min_m = Vec3f(f.x0, top_y, f.z0);
    box.max_m = Vec3f(f.x1, top_y + item.size_m.y(), f.z1);
    if (!box_free(box, support)) continue;
    add(item, Vec3f(center.x(), top_y, center.y()), yaw, Mount::surface, support, false, -1);
    return true;
  }
  return false;
}

bool RoomFurnisher::place_on(const CatalogItem& item, int support, const Vec2f& local, float base_y) {
  const PlacedObject base = layout_->objects[support];
  const Vec2f center = world_of(base, local);
  const Rect2 f = rect_at(center, turned_by(item, base.yaw_deg));
  Box3f box;
  box.min_m = Vec3f(f.x0, base_y, f.z0);
  box.max_m = Vec3f(f.x1, base_y + item.size_m.y(), f.z1);
  if (!box_free(box, support)) return false;
  add(item, Vec3f(center.x(), base_y, center.y()), base.yaw_deg, Mount::surface, support, false, -1);
  return true;
}

int RoomFurnisher::place_shelf_row(const std::vector<const CatalogItem*>& all_items, int support, int count) {
  const PlacedObject base = layout_->objects[support];
  const CatalogItem& shelf = *base.item;
  // the levels an object can stand on, each with the free height above it
  std::vector<std::pair<float, float>> levels;
  const auto& heights = shelf.shelf_heights_m;
  for (size_t i = 0; i < heights.size(); ++i) {
    const float ceiling = i + 1 < heights.size() ? heights[i + 1] - kShelfBoard_m : shelf.size_m.y() - kShelfBoard_m;
    levels.push_back({heights[i], ceiling - heights[i]});
  }
  if (levels.empty() && shelf.size_m.y() <= 1.9f) levels.push_back({shelf.size_m.y(), 0.5f});
  if (levels.empty() || count <= 0) return 0;
  // books stand upright in a row (those taller than wide), when there are such
  std::vector<const CatalogItem*> items;
  for (const CatalogItem* item : all_items) {
    if (item->size_m.y() >= item->size_m.x()) items.push_back(item);
  }
  if (items.empty()) items = all_items;
  const auto [level_y, clearance] = levels[std::uniform_int_distribution<size_t>(0, levels.size() - 1)(*rng_)];
  const float hx = 0.5f * shelf.size_m.x(), hz = 0.5f * shelf.size_m.z();
  const float lo = -hx + kShelfBoard_m + 0.005f, hi = hx - kShelfBoard_m - 0.005f;
  float cursor = lo + uniform(0.0f, 0.4f * (hi - lo));
  int placed = 0;
  for (int n = 0; n < count; ++n) {
    const CatalogItem& item = *items[static_cast<size_t>(n) % items.size()];
    const float w = item.size_m.x();
    if (cursor + w > hi) break;
    if (item.size_m.y() > clearance - 0.01f || item.size_m.z() > shelf.size_m.z() - 1.5f * kShelfBoard_m) continue;
    // front-aligned, so that nothing above hides it from the room
    const Vec2f local(cursor + 0.5f * w, hz - 0.01f - 0.5f * item.size_m.z());
    if (place_on(item, support, local, base.base_m.y() + level_y)) {
      ++placed;
      cursor += w + 0.003f;
    } else {
      cursor += 0.05f;
    }
  }
  return placed;
}

int RoomFurnisher::place_pillows(const std::vector<const CatalogItem*>& items, int support, int count) {
  const PlacedObject base = layout_->objects[support];
  const CatalogItem& seat = *base.item;
  const bool bed = seat.category == "bed";
  const float hx = 0.5f * seat.size_m.x(), hz = 0.5f * seat.size_m.z(), h = seat.size_m.y();
  const float seat_y = seat.seat_height_m > 0.0f ? seat.seat_height_m
                                                  : std::clamp(0.5f * h, bed ? 0.4f : 0.38f, bed ? 0.6f : 0.5f);
  std::vector<const CatalogItem*> upright, lying;
  for (const CatalogItem* item : items) (item->size_m.y() > item->size_m.z() ? upright : lying).push_back(item);
  if (upright.empty()) upright = lying;
  if (lying.empty()) lying = upright;
  const float y = base.base_m.y() + seat_y;
  int placed = 0;
  // `n` pillows (cycling through `row`) spread over [x0, x1], backs at z_back
  const auto row = [&](const std::vector<const CatalogItem*>& kinds, int n, float x0, float x1, float z_back) {
    float widest = 0.0f;
    for (int k = 0; k < n; ++k) widest = std::max(widest, kinds[static_cast<size_t>(k) % kinds.size()]->size_m.x());
    n = std::min(n, static_cast<int>((x1 - x0) / (widest + 0.02f)));
    const float slot = n > 0 ? (x1 - x0) / n : 0.0f;
    float depth = 0.0f;
    for (int k = 0; k < n; ++k) {
      const CatalogItem& item = *kinds[static_cast<size_t>(k) % kinds.size()];
      const Vec2f local(x0 + (k + 0.5f) * slot, z_back + 0.5f * item.size_m.z());
      if (place_on(item, support, local, y)) {
        ++placed;
        depth = std::max(depth, item.size_m.z());
      }
    }
    return depth;
  };
  if (bed) {
    // pillows of one kind lying at the head, cushions standing in front of them
    const int n_lying = std::min(count, seat.size_m.x() >= 1.2f ? 2 : 1);
    const float z_head = -hz + 0.08f;
    const float depth = row({lying.front()}, n_lying, -hx + 0.05f, hx - 0.05f, z_head);
    if (count > placed) row(upright, count - placed, -hx + 0.1f, hx - 0.1f, z_head + depth + 0.02f);
    return placed;
  }
  row(upright, count, -hx + kSeatArm_m, hx - kSeatArm_m, -hz + kSeatBack_m + 0.005f);
  return placed;
}

}  // namespace stegnav::scene
