#pragma once
// A furnished floor plan: where every piece of furniture stands.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "stegnav/core/geometry.hpp"
#include "stegnav/scene/catalog.hpp"
#include "stegnav/scene/floor_plan.hpp"

namespace stegnav::scene {

enum class Mount {
  floor,    // stands on the floor
  surface,  // stands on another object (PlacedObject::support): its top, a shelf or a seat
  wall,     // hangs on a wall (pictures, mirrors, clocks)
};

struct PlacedObject {
  const CatalogItem* item = nullptr;  // points into the catalog used
  int region_id = -1;                 // the room it is in
  Vec3f base_m = Vec3f::Zero();       // centre of its base (bottom face) in the world
  float yaw_deg = 0.0f;               // multiple of 90: the model's front (+z) turned about +y
  Mount mount = Mount::floor;
  int support = -1;                   // index of the object it stands on (Mount::surface)
  bool against_wall = false;

  // World bounding box: the item's size turned by yaw, on its base.
  Box3f bounds_m() const;
  // Footprint on the floor plane.
  Rect2 footprint() const;
};

struct FurnishConfig {
  float wall_thickness_m = 0.1f;  // walls are centred on the room edges
  float passage_m = 0.6f;         // free gap kept between furniture and to the walls
  float door_clearance_m = 1.0f;  // kept free in front of and behind each door
  int attempts_per_item = 40;     // random positions tried before an item is dropped
};

struct HouseLayout {
  FloorPlan plan;
  std::vector<PlacedObject> objects;
  int dropped_items = 0;  // wanted but found no free place
  // objects placed from a built-in primitive because the configured catalog
  // lacked their category (CatalogItem::primitive_fallback)
  int primitive_fallbacks = 0;
  // rooms furnished as hallways because what defines their type did not fit
  // (FloorPlan::rooms has the new type)
  int retyped_rooms = 0;
};

// Furnishes every room by its type with realistic co-occurrence, furniture
// first, then the clutter on and around it (pillows, books, cups, shoes,
// pictures ...), with repetition (sets of chairs, several pictures);
// deterministic for the generator state. Categories the catalog lacks are
// skipped (make_catalog gives a Sweet Home 3D catalog primitive fallbacks).
HouseLayout furnish(const FloorPlan& plan, const FurnitureCatalog& catalog, const FurnishConfig& config,
                    std::mt19937_64* rng);

// The layout's objects whose item is a primitive fallback (recounted from
// the objects, so it holds for layouts merged from several furnish() calls).
int count_primitive_fallbacks(const HouseLayout& layout);

}  // namespace stegnav::scene
