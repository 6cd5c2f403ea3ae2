#pragma once
// `<name>.scene_info.json`: what a generated scene holds, for describing
// its objects in words (the episode generator's language goals) and for
// drawing maps. Lengths in metres, points in the world frame (y up).
//
//   { "format": "stegnav scene_info 2", "scene": "00000-abcdefgh",
//     "wall_height_m": 2.6, "storeys": 2, "storey_height_m": 2.7,
//     "rooms":   [ { "region_id", "type", "polygon_xz": [[x, z], ...], "area_m2",
//                    "floor_id", "ceiling_id", "storey", "floor_y_m" } ],
//     "doors":   [ { "room_a", "room_b", "center_xz": [x, z], "along_x", "width_m", "storey" } ],
//     "objects": [ { "id", "category", "source", "item_id", "item_name",
//                    "bbox_min": [x, y, z], "bbox_max": [x, y, z], "region_id",
//                    "room_type", "color", "mount", "yaw_deg",
//                    "on": { "id", "category" }, "next_to": [ { "id", "category" } ] } ] }
//
// Ids are semantic.txt instance ids. "on" names what an object rests on: its
// supporting object, else its room's floor (category "floor") or, for a
// wall-hung object, the wall it hangs on (category "wall"). "next_to" lists up
// to kMaxNeighbours other objects of the same room whose footprints (boxes
// seen from above) are within kNextToGap_m, nearest first (ties by id);
// objects resting on one another are not listed as neighbours.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/core/geometry.hpp"
#include "stegnav/scene/catalog.hpp"
#include "stegnav/scene/house_layout.hpp"
#include "stegnav/scene/house_mesh.hpp"

namespace stegnav::scene {

constexpr const char* kSceneInfoFormat = "stegnav scene_info 2";  // 2: storeys
constexpr size_t kMaxNeighbours = 4;
constexpr float kNextToGap_m = 1.0f;

struct RoomInfo {
  int region_id = -1;
  std::string type;                 // to_string(RoomType), e.g. "living room"
  std::vector<Vec2f> polygon_xz;    // the floor outline, counter-clockwise seen from above
  double area_m2 = 0.0;
  std::uint32_t floor_id = 0;       // instance ids of the room's floor and ceiling
  std::uint32_t ceiling_id = 0;
  int storey = 0;                   // 0 = ground floor
  double floor_y_m = 0.0;           // the storey's floor height
};

struct DoorInfo {
  int room_a = -1, room_b = -1;  // -1 = outside
  Vec2f center_xz = Vec2f::Zero();
  bool along_x = true;           // the wall runs along x
  double width_m = 0.0;
  int storey = 0;
};

struct ObjectRef {
  std::uint32_t id = 0;
  std::string category;
  bool operator==(const ObjectRef& o) const { return id == o.id && category == o.category; }
};

struct ObjectInfo {
  std::uint32_t id = 0;     // semantic instance id
  std::string category;     // benchmark category, as in semantic.txt
  std::string source;       // catalog source: "primitives", "sh3d-default", ...
  std::string item_id;      // CatalogItem::id
  std::string item_name;    // CatalogItem::name
  Box3f bounds_m;           // world bounding box
  int region_id = -1;
  std::string room_type;
  std::string color;        // dominant colour name (color_palette())
  std::string mount;        // "floor", "surface" or "wall"
  double yaw_deg = 0.0;
  ObjectRef on;             // see the top of this file
  std::vector<ObjectRef> next_to;
};

struct SceneInfo {
  std::string scene;        // scene name, e.g. "00000-abcdefgh"
  double wall_height_m = 0.0;
  int storeys = 1;
  double storey_height_m = 0.0;  // floor to floor; 0 for one storey
  std::vector<RoomInfo> rooms;
  std::vector<DoorInfo> doors;
  std::vector<ObjectInfo> objects;  // in instance id order

  // nullptr when no object has this id.
  const ObjectInfo* find(std::uint32_t id) const;
};

// The scene info of a built house (the colour name is the item's, or the
// model's dominant colour when the item has none yet).
SceneInfo make_scene_info(const std::string& scene_name, const HouseLayout& layout, const HouseMesh& house,
                          const FurnitureCatalog& catalog, const HouseMeshConfig& config);

// Lengths are written rounded to 0.1 mm, so files stay readable and stable.
nlohmann::json scene_info_to_json(const SceneInfo& info);
// Strict: a missing or unknown field, or one of the wrong type, is a
// stegnav::Error naming `source` and the field ("objects[3].bbox_min").
SceneInfo scene_info_from_json(const nlohmann::json& json, const std::string& source);

void write_scene_info(const std::string& path, const SceneInfo& info);
SceneInfo read_scene_info(const std::string& path);

}  // namespace stegnav::scene
