#pragma once
// Checking a built house before it is written, with the simulator itself: the
// mesh becomes an in-memory scene (sim::make_scene_asset), a RayCaster and a
// navmesh (GOAT-Bench's: sim::goat_navmesh_settings), and then
//  (a) every object is seen from a navigable view point: a navmesh point of
//      the largest island within view_distance_m (horizontally) of the
//      object's bounding box, from which a ray from the camera
//      (camera_height_m above that point: the agent's sensor height, the only height it can
//      look from; it may pitch, so any direction counts) to one of a few
//      points of the object's box (centre, top centre, face centres, corners
//      pulled 20% towards the centre) first hits a triangle of that object;
//  (b) no object's box, shrunk by overlap_tolerance_m on every side, meets a
//      wall or lintel box or another object's shrunk box, except an object
//      and the object it stands on (touching is what standing means);
//  (c) every room has floor-level navmesh inside its walls (sampled at
//      5 cm), and the samples outside the objects' footprints belong to the
//      largest island (no room or pocket is cut off). Samples inside a
//      footprint stand on the object (a bathtub's bottom, a rug), not on the
//      room's floor. Pockets smaller than max_pocket_m2 are tolerated:
//      slivers in a corner behind furniture, too small to matter (no object
//      depends on them, as check (a) only counts view points on the largest
//      island).
// Problems are returned, not thrown: the generator retries the layout.
#include <memory>
#include <string>
#include <vector>

#include "stegnav/scene/house_layout.hpp"
#include "stegnav/scene/house_mesh.hpp"
#include "stegnav/sim/navmesh.hpp"
#include "stegnav/sim/ray_caster.hpp"

namespace stegnav::scene {

struct HouseValidationConfig {
  sim::NavMeshSettings navmesh = sim::goat_navmesh_settings();
  double view_distance_m = 1.0;      // view points within this horizontal distance of the object's box
  double camera_height_m = 1.5;      // above the view point's floor (AgentBodyConfig::sensor_height_m)
  double overlap_tolerance_m = 0.01;  // boxes shrunk by this before the intersection test
  int max_view_candidates = 48;      // view points tried per object (spread over all candidates)
  int view_points_kept = 4;          // seen view points kept per object in the result
  // floor level: navmesh height within this of y = 0 (in metres); higher
  // surfaces (bed and table tops) are not part of the room check
  double floor_level_m = 0.1;
  // cut-off pockets of floor (one island in one room) smaller than this
  // (in square metres) are tolerated; 0 = none
  double max_pocket_m2 = 0.1;
  // Throws stegnav::Error naming the bad field.
  void validate() const;
};

enum class HouseCheck {
  object_not_seen,        // (a)
  object_hits_wall,       // (b)
  object_hits_object,     // (b)
  room_not_navigable,     // (c): no navmesh inside the room
  room_cut_off,           // (c): some of the room's navmesh is off the largest island
};
std::string to_string(HouseCheck check);  // "object_not_seen", ...

struct HouseProblem {
  HouseCheck check = HouseCheck::object_not_seen;
  int object = -1;     // index in HouseLayout::objects, or -1
  int other = -1;      // the other object (object_hits_object) or StructureBox index (object_hits_wall)
  int room = -1;       // region id (room checks, and the object's room)
  std::string detail;  // one line for logs, e.g. "object 3 (chair, id 27): no view point sees it"
};

struct HouseValidation {
  std::vector<HouseProblem> problems;
  bool ok() const { return problems.empty(); }

  sim::RayCasterPtr caster;                 // the in-memory scene (untextured)
  std::shared_ptr<const sim::NavMesh> navmesh;  // null when the scene has no navigable floor at all
  // per object (layout order): up to view_points_kept feet positions on the
  // largest island from which it is seen (empty when not seen)
  std::vector<std::vector<Vec3f>> view_points_m;
  double largest_island_m2 = 0.0;
  double seconds = 0.0;  // wall time of the whole validation
};

// `name` names the in-memory scene in messages.
HouseValidation validate_house(const std::string& name, const HouseLayout& layout, const HouseMesh& house,
                               const HouseMeshConfig& mesh_config, const HouseValidationConfig& config = {});

}  // namespace stegnav::scene
