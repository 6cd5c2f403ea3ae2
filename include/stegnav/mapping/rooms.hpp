#pragma once
// Rooms from the agent's own 2D map. Segmentation by door clearance: free
// cells farther than door_clearance_m from any non-free cell are room
// "cores" (a doorway, narrower than twice the clearance, has none, so it
// separates the cores of the rooms it joins); the cores are grown back over
// the free cells by breadth-first search, so each free cell joins the core
// it is geodesically nearest to. Room types come from the scene-graph
// objects inside each room and the priors of core/room_priors.hpp. Limits
// in docs/mapping.md ("Scene graph").
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "stegnav/core/room_priors.hpp"
#include "stegnav/mapping/occupancy_grid.hpp"
#include "stegnav/mapping/scene_graph.hpp"

namespace stegnav::mapping {

// A room's index in one RoomMap (ids are not stable across re-segmentations).
enum class RoomId : std::int32_t {};
inline std::int32_t to_int(RoomId id) { return static_cast<std::int32_t>(id); }

struct RoomSegmentationConfig {
  // free cells farther than this (in metres) from every non-free cell are
  // room cores; doors of the generator are 0.95 m wide, > 0
  float door_clearance_m = 0.55f;
  float min_core_area_m2 = 0.5f;   // smaller cores are dropped (their cells join a neighbour), >= 0
  // free areas no core reaches become a room of their own when at least this large (in m^2), >= 0
  float min_room_area_m2 = 1.0f;
  // assign_rooms / label_rooms look this far (in metres) for a room cell
  // around an object's centre (objects stand on occupied cells), >= 0
  float object_search_m = 1.0f;
  // Throws stegnav::Error naming `where` and the bad field.
  void validate(const std::string& where) const;
};

struct Room {
  RoomId id{};
  std::vector<CellIndex> cells;          // in row-major order
  Vec2f center_xz_m = Vec2f::Zero();     // mean of its cells' centres (world x, z)
  float area_m2 = 0.0f;
  std::string type;                      // inferred room type, "" when unknown (label_rooms)
  std::string label;                     // the type, or "room <id>" (label_rooms)
};

class RoomMap {
 public:
  RoomMap() = default;

  const std::vector<Room>& rooms() const { return rooms_; }
  // Checked: the id must come from this map.
  const Room& room(RoomId id) const;
  // The room of a cell, nothing for a cell outside the grid or in no room.
  std::optional<RoomId> room_at(CellIndex cell) const;
  // The room of the cell under p (x, z), else of the nearest room cell
  // within max_distance_m (ties: the first cell in row-major order).
  std::optional<RoomId> room_near(const Vec3f& p_m, float max_distance_m) const;
  const RoomSegmentationConfig& config() const { return config_; }

 private:
  friend RoomMap segment_rooms(const OccupancyGrid2D& grid, const RoomSegmentationConfig& config);
  friend void label_rooms(const std::vector<ObjectNode>& nodes, const RoomPriors& priors, RoomMap* rooms);

  RoomSegmentationConfig config_;
  OccupancyGrid2D geometry_;               // the grid's size and placement (cells unused)
  std::vector<std::int32_t> room_of_cell_;  // row-major; -1 = no room
  std::vector<Room> rooms_;                 // index = id
};

// Splits the free cells of `grid` into rooms (see the top of this file).
RoomMap segment_rooms(const OccupancyGrid2D& grid, const RoomSegmentationConfig& config = {});

// Sets each room's type and label from the categories of the nodes whose
// centre lies in it (room_near with object_search_m): the priors' best room
// type, "room <id>" when none reaches the priors' min_score. When several
// rooms get one type, each is labelled "<type> <id>".
void label_rooms(const std::vector<ObjectNode>& nodes, const RoomPriors& priors, RoomMap* rooms);

}  // namespace stegnav::mapping
