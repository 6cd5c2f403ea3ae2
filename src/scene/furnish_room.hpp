#pragma once
// Private to src/scene: placing one room's furniture by its rules
// (furnish_room.cpp: on the floor and the walls; furnish_clutter.cpp: on
// tops, shelves and seats).
#include <random>
#include <vector>

#include "furnish_rules.hpp"
#include "stegnav/scene/house_layout.hpp"

namespace stegnav::scene {

class RoomFurnisher {
 public:
  RoomFurnisher(const FloorPlan& plan, const Room& room, const FurnitureCatalog& catalog,
                const FurnishConfig& config, std::mt19937_64* rng, HouseLayout* layout);
  // Applies the room type's rules in order. False, with nothing placed, when
  // the first rule is a must (probability 1: the bed of a bedroom) and
  // nothing of it fits.
  bool furnish();

 private:
  // The four walls of the room: the back of a wall item touches side s.
  enum Side { north = 0, south = 1, west = 2, east = 3 };
  static float yaw_for(Side side);

  void apply(const FurnitureRule& rule, size_t rule_index);
  // on_surface, on_shelf, on_seat: the count spread over the room's supports
  void apply_on_supports(const FurnitureRule& rule, std::vector<const CatalogItem*> items, int count);
  bool place_one(const FurnitureRule& rule, size_t rule_index, const CatalogItem& item, int partner);
  bool place_wall(const CatalogItem& item, int group, const Side* only_side, const float* along_hint);
  bool place_center(const CatalogItem& item, float extra_margin, bool rug);
  bool place_hang(const CatalogItem& item);
  bool place_surface(const CatalogItem& item, int support);
  // up to `count` items side by side on one shelf of `support` (cycling
  // through `items`); returns how many
  int place_shelf_row(const std::vector<const CatalogItem*>& items, int support, int count);
  // up to `count` pillows on the seat or bed `support`; returns how many
  int place_pillows(const std::vector<const CatalogItem*>& items, int support, int count);
  // an item on `support` with its centre at `local` (the support's frame,
  // metres from its base centre) and its base at `base_y`, if it meets nothing
  bool place_on(const CatalogItem& item, int support, const Vec2f& local, float base_y);
  // Whether a box meets no object of the room but `support` (3-D, touching allowed).
  bool box_free(const Box3f& box, int support) const;
  // Whether an item on a wall-backed `support` at [lo, hi] along the wall
  // leaves every other item on it beside, not behind or before it (so none hides another).
  bool side_by_side(int support, const Rect2& footprint) const;
  int place_beside(const CatalogItem& item, int partner, int count);
  int place_around(const CatalogItem& item, int partner, int count);
  bool place_in_front(const CatalogItem& item, int partner);

  // Whether a floor footprint is free; objects of `group` need only not overlap.
  bool floor_free(const Rect2& f, bool against_wall, int group) const;
  // The walls (bits 1 << Side) a floor footprint touches.
  int touched_walls(const Rect2& f) const;
  int add(const CatalogItem& item, const Vec3f& base, float yaw, Mount mount, int support, bool against_wall, int group);
  Side side_of(const PlacedObject& object) const;
  // Centre of a footprint of `size` whose back touches the wall on `side`.
  Vec2f against(Side side, float along, const Vec2f& size) const;

  // Every item of the first of the categories the catalog has, shuffled.
  std::vector<const CatalogItem*> candidates(const char* categories);
  int find_partner(const char* categories) const;
  // This room's objects of the categories, in placing order.
  std::vector<int> all_of(const char* categories) const;
  bool later_rule_surrounds(size_t rule_index, const std::string& category) const;
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(*rng_); }

  const Room& room_;
  const FurnitureCatalog& catalog_;
  const FurnishConfig& config_;
  std::mt19937_64* rng_;
  HouseLayout* layout_;
  Rect2 interior_;                 // floor inside the wall faces
  std::vector<Rect2> keep_out_;    // in front of and behind the doors
  std::vector<int> objects_;       // indices of this room's objects in layout_->objects
  std::vector<int> group_of_;      // parallel to objects_
};

}  // namespace stegnav::scene
