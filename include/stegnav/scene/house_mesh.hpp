#pragma once
// The render mesh of a furnished house, with the semantic instance of every
// triangle: what the HM3D writer puts on disk and the validation ray-casts.
//
// Instances are numbered 1.. in this order: for each room (region order) its
// floor slab then its ceiling; each WallSegment (plan order); each door's
// lintel (door order); with several storeys the stair parts (stair_parts
// order: per storey one "stair" instance for its steps and landing, its
// divider a "wall"; the top storey's "railing"s); each PlacedObject (layout
// order). Every instance has a
// distinct, deterministic, non-black colour (instance_color) and the region id
// of its room (a wall: the room on its first side, else the other).
#include <cstdint>
#include <vector>

#include "stegnav/core/mesh.hpp"
#include "stegnav/scene/house_layout.hpp"
#include "stegnav/sim/semantic_txt.hpp"

namespace stegnav::scene {

struct HouseMeshConfig {
  float wall_height_m = 2.6f;       // walls and ceilings (in metres), above the door height
  float door_height_m = 2.1f;       // top of the door openings (in metres); a lintel fills above
  float wall_thickness_m = 0.1f;    // walls centred on the room edges (in metres); FurnishConfig's
  float floor_thickness_m = 0.1f;   // floor slabs below each storey's floor (in metres)
  std::uint64_t material_seed = 0;  // picks the floor and wall colours of each room
  // Throws stegnav::Error naming the bad field.
  void validate() const;
};

// A solid box of the building: a wall segment or the lintel over a door.
struct StructureBox {
  Box3f box_m;
  int wall = -1;  // index in FloorPlan::walls, -1 for a lintel
  int door = -1;  // index in FloorPlan::doors for a lintel, else -1
};

// The wall and lintel boxes, walls first (plan order) then lintels (door
// order). A wall is extended past its ends by almost half the thickness
// (1 mm less, so that no faces of two walls are coplanar) so that corners
// close, except at the edge of a door opening.
std::vector<StructureBox> structure_boxes(const FloorPlan& plan, const HouseMeshConfig& config);

struct HouseMesh {
  TriangleMesh mesh;                            // world coordinates (y up, metres)
  std::vector<std::uint32_t> triangle_instance;  // one instance id per triangle
  sim::SemanticAnnotations semantics;           // id, colour, category, region of every instance
  std::vector<std::uint32_t> room_floor_instance;    // per room (region order): its floor's id
  std::vector<std::uint32_t> room_ceiling_instance;  // per room: its ceiling's id
  std::vector<std::uint32_t> structure_instance;     // per structure_boxes() entry: its id
  std::vector<std::uint32_t> object_instance;        // per PlacedObject (layout order): its id
};

// Every PlacedObject's model is catalog.model(*item) (the catalog the layout
// was furnished from), turned by its yaw and set on its base. Throws
// stegnav::Error when an object has no item or its model cannot be loaded
// or is empty, or when a plan of several storeys is not wall_height_m +
// floor_thickness_m from floor to floor.
HouseMesh build_house_mesh(const HouseLayout& layout, const FurnitureCatalog& catalog,
                           const HouseMeshConfig& config);

// The world bounding box of every instance's triangles, indexed by id
// (entry 0, and ids without triangles, stay empty).
std::vector<Box3f> instance_bounds(const HouseMesh& house);

// The semantic colour (0xRRGGBB) of instance id >= 1: distinct for ids below
// 2^24 and never black.
std::uint32_t instance_color(std::uint32_t id);

}  // namespace stegnav::scene
